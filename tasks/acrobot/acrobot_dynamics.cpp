#include "acrobot_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace neuroevo::acrobot {

State derivatives(const Physics& p, const State& s, double tau) {
  const double th1 = s[0], th2 = s[1], w1 = s[2], w2 = s[3];
  const double c2 = std::cos(th2), s2 = std::sin(th2);
  const double d1 = p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2.0 * p.l1 * p.lc2 * c2) + p.i1 + p.i2;
  const double d2 = p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.i2;
  const double phi2 = p.m2 * p.lc2 * p.g * std::cos(th1 + th2);
  const double phi1 = -p.m2 * p.l1 * p.lc2 * w2 * w2 * s2 - 2.0 * p.m2 * p.l1 * p.lc2 * w2 * w1 * s2 +
                      (p.m1 * p.lc1 + p.m2 * p.l1) * p.g * std::cos(th1) + phi2;
  const double a2 =
      (tau + d2 / d1 * phi1 - p.m2 * p.l1 * p.lc2 * w1 * w1 * s2 - phi2) / (p.m2 * p.lc2 * p.lc2 + p.i2 - d2 * d2 / d1);
  const double a1 = -(d2 * a2 + phi1) / d1;
  return {w1, w2, a1, a2};
}

State rk4_step(const Physics& p, const State& s, double tau, double h) {
  auto add = [](const State& a, const State& b, double k) {
    return State{a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2], a[3] + k * b[3]};
  };
  const State k1 = derivatives(p, s, tau);
  const State k2 = derivatives(p, add(s, k1, h / 2.0), tau);
  const State k3 = derivatives(p, add(s, k2, h / 2.0), tau);
  const State k4 = derivatives(p, add(s, k3, h), tau);
  State out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

State decide(const Physics& p, const State& s, double tau) {
  State x = s;
  for (int i = 0; i < p.substeps; ++i) x = rk4_step(p, x, tau, p.dt);
  x[0] = wrap_0_2pi(x[0]);
  x[1] = wrap_pi(x[1]);
  if (p.clip_velocity) {
    constexpr double pi = std::numbers::pi;
    x[2] = std::clamp(x[2], -4.0 * pi, 4.0 * pi);
    x[3] = std::clamp(x[3], -9.0 * pi, 9.0 * pi);
  }
  return x;
}

double energy(const Physics& p, const State& s) {
  const double th1 = s[0], th2 = s[1], w1 = s[2], w2 = s[3];
  const double c2 = std::cos(th2);
  const double d11 =
      p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2.0 * p.l1 * p.lc2 * c2) + p.i1 + p.i2;
  const double d12 = p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.i2;
  const double d22 = p.m2 * p.lc2 * p.lc2 + p.i2;
  const double kinetic = 0.5 * (d11 * w1 * w1 + 2.0 * d12 * w1 * w2 + d22 * w2 * w2);
  const double y1 = p.lc1 * std::sin(th1);
  const double y2 = p.l1 * std::sin(th1) + p.lc2 * std::sin(th1 + th2);
  return kinetic + p.g * (p.m1 * y1 + p.m2 * y2);
}

double wrap_0_2pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double r = std::fmod(a, two_pi);
  if (r < 0.0) r += two_pi;
  if (r >= two_pi) r = 0.0;
  return r;
}

double wrap_pi(double a) {
  constexpr double pi = std::numbers::pi;
  double r = wrap_0_2pi(a + pi) - pi;
  return r;
}

double angular_distance(double a, double b) {
  return std::abs(wrap_pi(a - b));
}

}  // namespace neuroevo::acrobot
