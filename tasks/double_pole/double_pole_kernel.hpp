#pragma once
// The one definition of the double pole's physics (NEAT 1.2.1's CartPole::step and its RK4), as templates over the
// lane type V: double for the scalar reference (`decide`, `derivatives` in double_pole.cpp) and simd::Batch for the
// lockstep episode batch. Both instantiations perform the same IEEE operations per lane in the same order, so they
// agree bit for bit (tests/test_neat.cpp checks it).
//
// sin and cos are glibc's bits (std::sin, std::cos: what the pole always used, so that every result stays as it was);
// the vector path computes them across the lanes with glibc's own algorithm (double_pole/glibc_sincos.hpp). The
// constant products of the equations (m·l, 0.75·m, h/2, h/6) are folded once per batch: each is the same correctly
// rounded product the equations computed before, so folding them changes no bit.
#include <cmath>
#include <cstdint>

#include "double_pole/double_pole.hpp"
#include "double_pole/glibc_sincos.hpp"
#include "neuroevo/simd.hpp"

namespace neuroevo::double_pole::kernel {

template <class V>
struct StateV {
  V x, dx, th1, dth1, th2, dth2;
};

// The constants of the equations of motion and of the integrator, folded once.
struct Coefficients {
  double gravity, cart_mass, m1, m2, l1, l2, mup;
  double ml1, ml2;   // pole mass × half-length
  double q1, q2;     // 0.75 × pole mass
  double force_mag;  // force_magnitude
  double h, h2, h6;  // tau, tau / 2, tau / 6
  // 1 / l_i when it is exact (l_i a power of two, as the long pole's 0.5): x / l_i is then x · (1 / l_i) bit for bit,
  // both being the correctly rounded x / l_i.
  bool l1_exact, l2_exact;
  double inv_l1, inv_l2;
  explicit Coefficients(const Physics& p)
      : gravity(p.gravity),
        cart_mass(p.cart_mass),
        m1(p.pole1_mass),
        m2(p.pole2_mass),
        l1(p.pole1_half_length),
        l2(p.pole2_half_length),
        mup(p.pole_friction),
        ml1(p.pole1_half_length * p.pole1_mass),
        ml2(p.pole2_half_length * p.pole2_mass),
        q1(0.75 * p.pole1_mass),
        q2(0.75 * p.pole2_mass),
        force_mag(p.force_magnitude),
        h(p.tau),
        h2(p.tau / 2),
        h6(p.tau / 6.0),
        l1_exact(power_of_two(p.pole1_half_length)),
        l2_exact(power_of_two(p.pole2_half_length)),
        inv_l1(1.0 / p.pole1_half_length),
        inv_l2(1.0 / p.pole2_half_length) {}
  // x > 0 a power of two whose reciprocal is a finite double.
  static bool power_of_two(double x) {
    int e = 0;
    return x > 0.0 && std::isfinite(1.0 / x) && std::frexp(x, &e) == 0.5 && std::frexp(1.0 / x, &e) == 0.5;
  }
};

// Which lanes of a V the caller will read (bit k: lane k); the others may hold anything.
using Live = std::uint32_t;
inline constexpr Live kAllLanes = ~Live{0};

// sin and cos of every live lane, glibc's bits. The scalar path calls std::sin and std::cos. The vector path runs
// glibc's own algorithm across the lanes (double_pole/glibc_sincos.hpp) where it reproduces libm on this machine, and
// calls std::sin and std::cos lane by lane for the arguments that algorithm branch does not cover (|x| ≥ 0.85546875,
// NaN) and on machines where it does not reproduce libm.
inline void sin_cos(double a, double& s, double& c, Live /*live*/ = kAllLanes) {
  s = std::sin(a);
  c = std::cos(a);
}
template <class A>
void sin_cos_lanes(const simd::BatchOf<A>& a, simd::BatchOf<A>& s, simd::BatchOf<A>& c, Live live) {
  using B = simd::BatchOf<A>;
  alignas(A::alignment()) double v[B::size], sv[B::size] = {}, cv[B::size] = {};
  a.store_aligned(v);
  for (std::size_t k = 0; k < B::size; ++k)
    if (((live >> k) & 1U) != 0) sin_cos(v[k], sv[k], cv[k]);
  s = B::load_aligned(sv);
  c = B::load_aligned(cv);
}
// The lanes beyond the replica's branch (or lanes the caller does not read, holding anything): libm for those, out of
// line (the pole's angles never get there while it balances).
template <class A>
[[gnu::noinline]] void sin_cos_beyond(const simd::BatchOf<A>& a, simd::BatchOf<A>& s, simd::BatchOf<A>& c, Live live) {
  using B = simd::BatchOf<A>;
  alignas(A::alignment()) double v[B::size], sv[B::size], cv[B::size];
  a.store_aligned(v);
  s.store_aligned(sv);
  c.store_aligned(cv);
  for (std::size_t k = 0; k < B::size; ++k)
    if (((live >> k) & 1U) != 0 && !(simd::abs(v[k]) < glibc::kTableBelow)) sin_cos(v[k], sv[k], cv[k]);
  s = B::load_aligned(sv);
  c = B::load_aligned(cv);
}
// Inline in the kernel: a call would make the kernel spill every live register around it.
template <class A>
[[gnu::always_inline]] inline void sin_cos(const simd::BatchOf<A>& a, simd::BatchOf<A>& s, simd::BatchOf<A>& c,
                                           Live live = kAllLanes) {
  using B = simd::BatchOf<A>;
  static const bool replica = glibc::matches_libm();
  if (!replica) [[unlikely]] {
    sin_cos_lanes(a, s, c, live);
    return;
  }
  const simd::MaskIn<A> covered = simd::abs(a) < B(glibc::kTableBelow);  // false for NaN
  glibc::replica(simd::select(covered, a, B(0.0)), s, c);
  if (!xsimd::all(covered)) [[unlikely]]
    sin_cos_beyond(a, s, c, live);
}

// ds/dt under `force` (Wieland's equations with pole friction, as NEAT 1.2.1 writes them):
//   f_i = m_i l_i θ̇_i² sin θ_i + 0.75 m_i cos θ_i (μ θ̇_i / (m_i l_i) + g sin θ_i)      m̃_i = m_i (1 − 0.75 cos² θ_i)
//   ẍ = (F + f_1 + f_2) / (m̃_1 + m̃_2 + M)      θ̈_i = −0.75 (ẍ cos θ_i + g sin θ_i + μ θ̇_i / (m_i l_i)) / l_i
template <class V>
[[gnu::always_inline]] inline StateV<V> derivatives(const Coefficients& k, const StateV<V>& s, const V& force,
                                                    Live live = kAllLanes) {
  V s1, c1, s2, c2;
  sin_cos(s.th1, s1, c1, live);
  sin_cos(s.th2, s2, c2, live);
  const V gs1 = V(k.gravity) * s1, gs2 = V(k.gravity) * s2;
  const V t1 = V(k.mup) * s.dth1 / V(k.ml1), t2 = V(k.mup) * s.dth2 / V(k.ml2);
  const V f1 = V(k.ml1) * s.dth1 * s.dth1 * s1 + V(k.q1) * c1 * (t1 + gs1);
  const V f2 = V(k.ml2) * s.dth2 * s.dth2 * s2 + V(k.q2) * c2 * (t2 + gs2);
  const V m1 = V(k.m1) * (V(1.0) - V(0.75) * c1 * c1);
  const V m2 = V(k.m2) * (V(1.0) - V(0.75) * c2 * c2);
  const V xacc = (force + f1 + f2) / (m1 + m2 + V(k.cart_mass));
  const V n1 = V(-0.75) * (xacc * c1 + gs1 + t1), n2 = V(-0.75) * (xacc * c2 + gs2 + t2);
  const V a1 = k.l1_exact ? n1 * V(k.inv_l1) : n1 / V(k.l1);
  const V a2 = k.l2_exact ? n2 * V(k.inv_l2) : n2 / V(k.l2);
  return {s.dx, xacc, s.dth1, a1, s.dth2, a2};
}

template <class V>
StateV<V> advance(const StateV<V>& a, const StateV<V>& d, const V& step) {
  return {a.x + step * d.x,       a.dx + step * d.dx,   a.th1 + step * d.th1,
          a.dth1 + step * d.dth1, a.th2 + step * d.th2, a.dth2 + step * d.dth2};
}

// One decision: two RK4 steps of tau holding the force of output a ∈ [0, 1], (a − 0.5) · force_magnitude · 2. Lanes
// outside `live` are left unspecified (their sin and cos are not computed).
template <class V>
StateV<V> decide(const Coefficients& k, StateV<V> x, const V& output, Live live = kAllLanes) {
  const V force = (output - V(0.5)) * V(k.force_mag) * V(2.0);
  const V h(k.h), h2(k.h2), h6(k.h6), two(2.0);
  auto rk4 = [&](const V& xi, const V& d1, const V& d2, const V& d3, const V& d4) {
    return xi + h6 * (d1 + two * d2 + two * d3 + d4);
  };
  for (int i = 0; i < 2; ++i) {
    const StateV<V> k1 = derivatives(k, x, force, live);
    const StateV<V> k2 = derivatives(k, advance(x, k1, h2), force, live);
    const StateV<V> k3 = derivatives(k, advance(x, k2, h2), force, live);
    const StateV<V> k4 = derivatives(k, advance(x, k3, h), force, live);
    x = {rk4(x.x, k1.x, k2.x, k3.x, k4.x),           rk4(x.dx, k1.dx, k2.dx, k3.dx, k4.dx),
         rk4(x.th1, k1.th1, k2.th1, k3.th1, k4.th1), rk4(x.dth1, k1.dth1, k2.dth1, k3.dth1, k4.dth1),
         rk4(x.th2, k1.th2, k2.th2, k3.th2, k4.th2), rk4(x.dth2, k1.dth2, k2.dth2, k3.dth2, k4.dth2)};
  }
  return x;
}

// Failure: the cart beyond ±2.4 m or a pole beyond ±0.628329 rad (36°).
template <class V>
simd::MaskOf<V> failed(const StateV<V>& s) {
  const V limit(0.628329);
  return simd::either(simd::either(simd::abs(s.x) > V(2.4), simd::abs(s.th1) > limit), simd::abs(s.th2) > limit);
}

}  // namespace neuroevo::double_pole::kernel
