#pragma once
// The truck backer-upper's kinematics and episode rules (Nguyen & Widrow 1990, in the form of Koza 1992, §11.2), as
// templates over the lane type V: double is the scalar reference, simd::Batch the lockstep path. Both perform the same
// IEEE operations per lane (sin, cos and atan2 from neuroevo/vmath.hpp), so they agree bit for bit
// (tests/test_truck.cpp checks it).
//
// State: (x, y) the centre of the trailer's rear, θt the trailer heading and θc the cab heading, absolute, in
// radians; the loading dock is the origin and a docked trailer has θt = 0 (its rear towards −x). Per decision the cab
// backs a distance r with steering u, |u| ≤ u_max (clipped):
//   A = r cos u,  B = A cos(θc − θt),  C = A sin(θc − θt)
//   x' = x − B cos θt,  y' = y − B sin θt
//   θc' = atan2(dc sin θc − r cos θc sin u,  dc cos θc + r sin θc sin u)
//   θt' = atan2(ds sin θt − C cos θt,  ds cos θt + C sin θt)          (dc: cab length, ds: trailer length)
#include <numbers>

#include "neuroevo/simd.hpp"
#include "neuroevo/vmath.hpp"

namespace truck::kernel {

using neuroevo::simd::select;
namespace simd = neuroevo::simd;
namespace vm = neuroevo::vm;

struct Geometry {
  double r;          // distance backed per decision
  double cab;        // dc
  double trailer;    // ds
  double max_steer;  // u_max (radians)
};

struct Rules {
  double dock_tolerance;  // docked when x² + y² + θt² < this
  double jackknife;       // |θc − θt| above this (radians) ends the episode
  double x_max, y_max;    // the yard: 0 ≤ x ≤ x_max, |y| ≤ y_max
};

template <class V>
struct StateV {
  V x, y, tt, tc;
};

// The angle a − b in (−π, π] for a, b in (−π, π] (one correction either way).
template <class V>
V angle_difference(const V& a, const V& b) {
  const V pi(std::numbers::pi), two_pi(2.0 * std::numbers::pi);
  V d = a - b;
  d = select(d > pi, d - two_pi, d);
  return select(d <= simd::neg(pi), d + two_pi, d);
}

// One decision: back up by r with steering u (clipped to ±u_max).
template <class V>
StateV<V> back_up(const Geometry& g, const StateV<V>& s, const V& steer) {
  const V u = simd::min(simd::max(steer, V(-g.max_steer)), V(g.max_steer));
  V su, cu, sd, cd, stt, ctt, stc, ctc;
  vm::sincos(u, su, cu);
  vm::sincos(s.tc - s.tt, sd, cd);
  vm::sincos(s.tt, stt, ctt);
  vm::sincos(s.tc, stc, ctc);
  const V a = V(g.r) * cu;
  const V b = a * cd;
  const V c = a * sd;
  StateV<V> n;
  n.x = s.x - b * ctt;
  n.y = s.y - b * stt;
  n.tc = vm::atan2(V(g.cab) * stc - V(g.r) * ctc * su, V(g.cab) * ctc + V(g.r) * stc * su);
  n.tt = vm::atan2(V(g.trailer) * stt - c * ctt, V(g.trailer) * ctt + c * stt);
  return n;
}

// How a state ends an episode (masks), and how close it is to docked.
template <class V>
struct Verdict {
  simd::MaskOf<V> docked, jackknifed, outside;
  V error;  // sqrt(x² + y² + (10 θt)²): 10 length units per radian of heading
};

template <class V>
Verdict<V> judge(const Rules& rules, const StateV<V>& s) {
  Verdict<V> v;
  v.docked = s.x * s.x + s.y * s.y + s.tt * s.tt < V(rules.dock_tolerance);
  v.jackknifed = simd::abs(angle_difference(s.tc, s.tt)) > V(rules.jackknife);
  v.outside = simd::either(simd::either(s.x<V(0.0), s.x> V(rules.x_max)), simd::abs(s.y) > V(rules.y_max));
  const V h = V(10.0) * s.tt;
  v.error = simd::sqrt(s.x * s.x + s.y * s.y + h * h);
  return v;
}

// The dock's bearing from the trailer's rear, relative to the direction the trailer backs in, in (−π, π]: the rear
// backs along θt + π and the dock lies along atan2(−y, −x) from it, so the bearing is atan2(y, x) − θt (wrapped).
// 0 when the trailer backs straight at the dock; a docked trailer on the x axis has 0.
template <class V>
V dock_bearing(const StateV<V>& s) {
  return angle_difference(vm::atan2(s.y, s.x), s.tt);
}

// Fitness in [0, 1]: docked at decision t of T: 0.5 + 0.5 (1 − t/T) (docked and fast beats docked); otherwise
// 0.5 / (1 + error/10) at the end (close beats far, never as good as docked).
template <class V>
V closeness(const V& error) {
  return V(0.5) / (V(1.0) + error / V(10.0));
}

template <class V>
V docked_fitness(const V& t, int max_steps) {
  return V(0.5) + V(0.5) * (V(1.0) - t / V(static_cast<double>(max_steps)));
}

}  // namespace truck::kernel
