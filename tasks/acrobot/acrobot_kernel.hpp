#pragma once
// The one definition of the Acrobot's physics and reward (docs/design.md §3), as templates over the lane type V: double
// for the scalar reference (acrobot_dynamics.cpp, capture_region.cpp) and simd::Batch for the lockstep episode batch
// (acrobot_task.cpp). Both instantiations perform the same IEEE operations per lane, so they agree bit for bit
// (tests/test_acrobot.cpp checks it).
#include <numbers>

#include "acrobot/acrobot_dynamics.hpp"
#include "acrobot/capture_region.hpp"
#include "neuroevo/vmath.hpp"

namespace neuroevo::acrobot::kernel {

using simd::select;

template <class V>
struct StateV {
  V th1, th2, w1, w2;
};

// The constant parts of the equations of motion, folded once per batch.
struct Coefficients {
  double d1_const, d1_cos;  // d1 = d1_const + d1_cos·cos θ2
  double d2_const, d2_cos;  // d2 = d2_const + d2_cos·cos θ2
  double h;                 // m2·l1·lc2 (the Coriolis / centrifugal factor)
  double g1, g2;            // (m1·lc1 + m2·l1)·g and m2·lc2·g
  double a2_den;            // m2·lc2² + I2
  explicit Coefficients(const Physics& p)
      : d1_const(p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2) + p.i1 + p.i2),
        d1_cos(2.0 * p.m2 * p.l1 * p.lc2),
        d2_const(p.m2 * p.lc2 * p.lc2 + p.i2),
        d2_cos(p.m2 * p.l1 * p.lc2),
        h(p.m2 * p.l1 * p.lc2),
        g1((p.m1 * p.lc1 + p.m2 * p.l1) * p.g),
        g2(p.m2 * p.lc2 * p.g),
        a2_den(p.m2 * p.lc2 * p.lc2 + p.i2) {}
};

// ds/dt under torque tau:
//   d1 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 cos θ2) + I1 + I2      d2 = m2 (lc2² + l1 lc2 cos θ2) + I2
//   φ2 = m2 lc2 g cos(θ1 + θ2)
//   φ1 = −m2 l1 lc2 θ̇2² sin θ2 − 2 m2 l1 lc2 θ̇2 θ̇1 sin θ2 + (m1 lc1 + m2 l1) g cos θ1 + φ2
//   θ̈2 = (τ + d2/d1 φ1 − m2 l1 lc2 θ̇1² sin θ2 − φ2) / (m2 lc2² + I2 − d2²/d1)      θ̈1 = −(d2 θ̈2 + φ1) / d1
// Negation is simd::neg (a sign flip on both paths). cos(θ1 + θ2) comes from the angle-sum identity, so one sincos per
// angle serves all three terms.
template <class V>
StateV<V> derivatives(const Coefficients& k, const StateV<V>& s, const V& tau) {
  V s1, c1, s2, c2;
  vm::sincos(s.th1, s1, c1);
  vm::sincos(s.th2, s2, c2);
  const V c12 = c1 * c2 - s1 * s2;
  const V d1 = V(k.d1_const) + V(k.d1_cos) * c2;
  const V d2 = V(k.d2_const) + V(k.d2_cos) * c2;
  const V phi2 = V(k.g2) * c12;
  const V hs2 = V(k.h) * s2;
  const V phi1 = simd::neg(hs2 * s.w2 * s.w2) - V(2.0) * hs2 * s.w2 * s.w1 + V(k.g1) * c1 + phi2;
  const V a2 = (tau + d2 / d1 * phi1 - hs2 * s.w1 * s.w1 - phi2) / (V(k.a2_den) - d2 * d2 / d1);
  const V a1 = simd::neg(d2 * a2 + phi1) / d1;
  return {s.w1, s.w2, a1, a2};
}

template <class V>
StateV<V> axpy(const StateV<V>& s, const StateV<V>& d, const V& h) {
  return {s.th1 + h * d.th1, s.th2 + h * d.th2, s.w1 + h * d.w1, s.w2 + h * d.w2};
}

// One classic RK4 step of length h.
template <class V>
StateV<V> rk4_step(const Coefficients& k, const StateV<V>& s, const V& tau, double h) {
  const V half(h / 2.0), full(h), sixth(h / 6.0), two(2.0);
  const StateV<V> k1 = derivatives(k, s, tau);
  const StateV<V> k2 = derivatives(k, axpy(s, k1, half), tau);
  const StateV<V> k3 = derivatives(k, axpy(s, k2, half), tau);
  const StateV<V> k4 = derivatives(k, axpy(s, k3, full), tau);
  auto combine = [&](const V& x, const V& a, const V& b, const V& c, const V& d) {
    return x + sixth * (a + two * b + two * c + d);
  };
  return {combine(s.th1, k1.th1, k2.th1, k3.th1, k4.th1), combine(s.th2, k1.th2, k2.th2, k3.th2, k4.th2),
          combine(s.w1, k1.w1, k2.w1, k3.w1, k4.w1), combine(s.w2, k1.w2, k2.w2, k3.w2, k4.w2)};
}

// Angle to [0, 2π): a − 2π·floor(a / 2π), then one correction either way for the rounding at the ends.
template <class V>
V wrap_0_2pi(const V& a) {
  const V two_pi(2.0 * std::numbers::pi);
  V r = a - simd::floor(a / two_pi) * two_pi;
  r = select(r < V(0.0), r + two_pi, r);
  return select(r >= two_pi, r - two_pi, r);
}

template <class V>
V wrap_pi(const V& a) {
  const V pi(std::numbers::pi);
  return wrap_0_2pi(a + pi) - pi;
}

template <class V>
V angular_distance(const V& a, const V& b) {
  return simd::abs(wrap_pi(a - b));
}

// One decision: `substeps` RK4 steps of dt holding tau, angles wrapped, velocities clipped if enabled.
template <class V>
StateV<V> decide(const Physics& p, const Coefficients& k, StateV<V> x, const V& tau) {
  for (int i = 0; i < p.substeps; ++i) x = rk4_step(k, x, tau, p.dt);
  x.th1 = wrap_0_2pi(x.th1);
  x.th2 = wrap_pi(x.th2);
  if (p.clip_velocity) {
    constexpr double pi = std::numbers::pi;
    x.w1 = simd::min(simd::max(x.w1, V(-4.0 * pi)), V(4.0 * pi));
    x.w2 = simd::min(simd::max(x.w2, V(-9.0 * pi)), V(9.0 * pi));
  }
  return x;
}

template <class V>
struct RewardV {
  V fp, fv, fd, reward;
  simd::MaskOf<V> in_capture;
};

// Eqs. 2–4 after decision number ts (1 after the first decision) of at most d_max.
template <class V>
RewardV<V> reward_terms(const CaptureRegion& region, DurationReward duration, const StateV<V>& s, const V& ts,
                        int d_max) {
  const V up(std::numbers::pi / 2.0), one(1.0), zero(0.0);
  const V tol(region.position_tolerance);
  const V th12 = s.th1 + s.th2;
  const auto in_window = simd::both(angular_distance(s.th1, up) <= tol, angular_distance(th12, up) <= tol);
  RewardV<V> r;
  // Eq. 2: 1 in the window, else the feet's height normalised to [0, 1].
  r.fp = select(in_window, one, (vm::sin(s.th1) + vm::sin(th12) + V(2.0)) / V(4.0));
  // Eq. 3
  const V v1 = simd::abs(s.w1), v2 = simd::abs(s.w2);
  const V limit(region.velocity_limit), vtol(region.velocity_tolerance);
  const auto too_fast = simd::either(v1 > limit, v2 > limit);
  const auto small =
      region.velocity_rule == VelocityRule::Any ? simd::either(v1 < vtol, v2 < vtol) : simd::both(v1 < vtol, v2 < vtol);
  const V partial = (V(2.0) * limit - v1 - v2) / (V(2.0) * limit);
  r.fv = select(simd::either(simd::negate(in_window), too_fast), zero, select(small, one, partial));
  // Eq. 4 (docs/design.md §3 F_d: a faster arrival scores more unless as_printed)
  const V dm(static_cast<double>(d_max));
  const V fd = duration == DurationReward::Faster ? (dm - ts) / dm : ts / dm;
  r.fd = select(r.fv == one, fd, zero);
  r.reward = (r.fp + r.fv + r.fd) / V(3.0);
  r.in_capture = simd::both(in_window, r.fv == one);
  return r;
}

}  // namespace neuroevo::acrobot::kernel
