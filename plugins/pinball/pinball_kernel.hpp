#pragma once
// Pinball decisions in lockstep: `decide_lanes` runs one decision (pinball::decide, PinBall.step) on simd::kWidth
// balls at once (V = simd::Batch) or on one (V = double), with the same bits as pinball::decide for every lane.
//
// The thrust, the clip, the moves, the target test, the drag and the bounds check are the same IEEE operations
// as pinball::decide, as masked lane arithmetic. The collision test is where lanes differ: an obstacle's response
// needs atan2, cos and sin (libm) and branches per edge. It is done in two steps:
//
//  1. A filter, vectorised, that may answer "this lane might touch an edge in this sub-step" when it does not, but
//     never the reverse. Once per decision it keeps the edges any lane of the block can reach at all (within
//     r + T + 2δ of where it starts, T bounding how far it can travel in the decision; polygons by their bounding box
//     first), each with the first sub-step at which a lane moving at most its bound per move could be within r of it;
//     then every sub-step tests the lanes against the kept edges due (within r + 2δ). The edge tests are
//     division-free bounds: the rectangle of half-width R around the segment (|cross| ≤ R·|e|,
//     −R·|e| ≤ (p − a)·e ≤ |e|² + R·|e|), which holds the set of points within R of it.
//  2. For each lane the filter flags, `pinball::bounce` (the reference's own scalar code) for that sub-step.
//
// A lane the filter does not flag has no edge within r + δ, so the reference's test, `dot(d, d) <= r*r` on the
// computed closest point, is false for every edge: no polygon is hit and the reference changes nothing in that
// sub-step — which is what the kernel does. The slack δ exceeds every rounding error involved: S bounds the size of
// every coordinate in the decision (1 + the table's largest |coordinate| + |p| + T); each of the ≤ n + 1 moves rounds
// the position by at most S·2⁻⁵³, and the reference's and the filter's distance computations (a few operations on
// magnitudes ≤ 2S) err by a few S·2⁻⁵³; δ = (n + 20)·S·10⁻¹⁴ is about 100 times their sum. T bounds the path by the
// L1 speed (|ẋ| + |ẏ|, at least the speed; a bounce keeps the speed to a few ulp, so ×(1 + 10⁻⁹)). Lanes outside
// the range the bound was worked out for (|x|, |y| ≤ 10⁶, which only a start point can break) and tables outside it
// (a coordinate beyond 10⁶, an edge whose |e|² is below 10⁻¹⁰⁰ without being a repeated point) are flagged in every
// sub-step instead: always correct, only slower. A repeated point (e = 0 exactly) is never hit by the reference
// (t = 0/0 is NaN, so the distance test is false) and is left out.
//
// The target test `sqrt(d²) < R` is `d² < T` with T the least double whose correctly rounded square root is ≥ R
// (sqrt is monotonic), so no square root per sub-step.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "neuroevo/simd.hpp"
#include "pinball_physics.hpp"

namespace pinball::kernel {

namespace simd = neuroevo::simd;

// One polygon edge a → b: a, e = b − a, |e|² and |e| (as the reference computes dir and dot(dir, dir)).
struct Edge {
  double ax, ay, ex, ey, ee, len;
};
// A polygon's bounding box and its edges [first, last) in Plan::edges.
struct Box {
  double min_x, min_y, max_x, max_y;
  std::uint32_t first, last;
};

// What the kernel precomputes from a table and the physics (shared, read-only, by every batch of a task).
struct Plan {
  Table table;
  Physics physics;
  std::vector<Edge> edges;
  std::vector<Box> boxes;
  double reach = 0.0;       // the largest |coordinate| of the table's polygons
  double goal_below = 0.0;  // sqrt(x) < target radius exactly when x < goal_below (x ≥ 0)
  bool flag_all = false;    // the table is outside the filter's error bound: every lane is flagged every sub-step
};

// The least double x ≥ 0 with std::sqrt(x) ≥ radius (a bisection over the bit patterns of non-negative doubles,
// whose order is their value's; +∞ has sqrt +∞ ≥ any radius).
inline double sqrt_at_least(double radius) {
  std::uint64_t lo = 0, hi = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity());
  if (std::sqrt(0.0) >= radius) return 0.0;
  while (hi - lo > 1) {  // sqrt(lo) < radius ≤ sqrt(hi)
    const std::uint64_t mid = lo + (hi - lo) / 2;
    if (std::sqrt(std::bit_cast<double>(mid)) >= radius)
      hi = mid;
    else
      lo = mid;
  }
  return std::bit_cast<double>(hi);
}

inline Plan make_plan(const Table& t, const Physics& ph) {
  constexpr double kRange = 1e6;
  Plan k{t, ph, {}, {}, 0.0, sqrt_at_least(t.target_radius), false};
  for (const Polygon& poly : t.polygons) {
    const std::size_t n = poly.points.size();
    Box box{std::numeric_limits<double>::infinity(),    std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(),   -std::numeric_limits<double>::infinity(),
            static_cast<std::uint32_t>(k.edges.size()), 0};
    for (std::size_t j = 0; j < n; ++j) {
      const Vec a = poly.points[j], b = poly.points[(j + 1) % n];
      k.reach = std::max({k.reach, std::abs(a.x), std::abs(a.y)});
      box.min_x = std::min(box.min_x, a.x);
      box.max_x = std::max(box.max_x, a.x);
      box.min_y = std::min(box.min_y, a.y);
      box.max_y = std::max(box.max_y, a.y);
      const Vec e = b - a;
      const double ee = dot(e, e);
      if (e.x == 0.0 && e.y == 0.0) continue;  // a repeated point: never hit
      if (!(ee >= 1e-100)) k.flag_all = true;
      k.edges.push_back({a.x, a.y, e.x, e.y, ee, std::sqrt(ee)});
    }
    box.last = static_cast<std::uint32_t>(k.edges.size());
    if (box.last > box.first) k.boxes.push_back(box);
  }
  if (!(k.reach <= kRange) || !(t.ball_radius > 0.0 && t.ball_radius < 0.5) || ph.substeps < 1) k.flag_all = true;
  return k;
}

// The least of the lanes (all of them; NaN-free input).
inline double lowest(double x) {
  return x;
}
inline double lowest(const simd::Batch& x) {
  alignas(64) double v[simd::kWidth];
  x.store_aligned(v);
  return *std::min_element(v, v + simd::kWidth);
}

// An edge kept for a decision, and the first sub-step at which any lane of the block can reach it.
struct Near {
  std::uint32_t edge;
  int from;
};

template <class V>
struct Balls {
  V px, py, vx, vy;
};

// Whether lanes at (px, py) are within `reach` of edge `e` (a superset: the rectangle around the segment).
template <class V>
simd::MaskOf<V> near_edge(const Edge& e, const V& px, const V& py, const V& reach) {
  const V ax = px - V(e.ax), ay = py - V(e.ay);
  const V along = ax * V(e.ex) + ay * V(e.ey);
  const V across = ax * V(e.ey) - ay * V(e.ex);
  const V slack = reach * V(e.len);
  return simd::both(simd::both(simd::abs(across) <= slack, simd::neg(slack) <= along), along <= V(e.ee) + slack);
}

// One decision of the lanes in `live` (the others keep their state); actions are 0 … 4 as doubles. Returns the lanes
// that reached the target. `near` is scratch space (the edges kept for this decision).
template <class V>
simd::MaskOf<V> decide_lanes(const Plan& k, Balls<V>& s, const V& action, simd::MaskOf<V> live,
                             std::vector<Near>& near) {
  using M = simd::MaskOf<V>;
  constexpr std::size_t w = simd::width_of<V>;
  const Table& t = k.table;
  const Physics& ph = k.physics;
  const double r = t.ball_radius;
  const int n = ph.substeps;

  // pinball::push.
  const V xc = simd::select(action == V(0.0), V(1.0), simd::select(action == V(2.0), V(-1.0), V(0.0)));
  const V yc = simd::select(action == V(1.0), V(1.0), simd::select(action == V(3.0), V(-1.0), V(0.0)));
  V vx = simd::min(simd::max(s.vx + xc * V(ph.thrust), V(-ph.velocity_clip)), V(ph.velocity_clip));
  V vy = simd::min(simd::max(s.vy + yc * V(ph.thrust), V(-ph.velocity_clip)), V(ph.velocity_clip));
  vx = simd::select(live, vx, s.vx);
  vy = simd::select(live, vy, s.vy);
  V px = s.px, py = s.py;
  // One move (pinball::move: v·r/20), recomputed only where a bounce changes v.
  V mx = (vx * V(r)) / V(20.0), my = (vy * V(r)) / V(20.0);

  // The filter's bounds for this decision: how far one move can take a lane, and how far the decision's n + 1 moves
  // at most (a bounce keeps the speed, and the L1 speed is at least the speed).
  const V stride = (simd::abs(vx) + simd::abs(vy)) * V(r / 20.0 * (1.0 + 1e-9));
  const V travel = stride * V(static_cast<double>(n + 1));
  const V size = V(1.0 + k.reach) + simd::abs(px) + simd::abs(py) + travel;
  const V slack = size * V(static_cast<double>(n + 20) * 1e-14);
  M flagged = simd::negate(simd::both(simd::abs(px) <= V(1e6), simd::abs(py) <= V(1e6)));
  if (k.flag_all) flagged = live;
  flagged = simd::both(flagged, live);
  const M filtered = simd::both(live, simd::negate(flagged));
  near.clear();
  if (simd::any(filtered)) {
    const V reach = V(r) + travel + slack + slack;
    const V gap = V(r) + V(4.0) * slack;
    const V never(std::numeric_limits<double>::infinity());
    for (const Box& b : k.boxes) {
      const M in_box = simd::both(simd::both(V(b.min_x) - reach <= px, px <= V(b.max_x) + reach),
                                  simd::both(V(b.min_y) - reach <= py, py <= V(b.max_y) + reach));
      const M lanes = simd::both(filtered, in_box);
      if (!simd::any(lanes)) continue;
      for (std::uint32_t e = b.first; e < b.last; ++e) {
        const Edge& g = k.edges[e];
        const M close = simd::both(lanes, near_edge(g, px, py, reach));
        if (!simd::any(close)) continue;
        // A lower bound on the lane's distance to the segment (to its line, or beyond an end along it), and the
        // moves it takes to come within r of it at `stride` per move: no test is needed before then.
        const V ax = px - V(g.ax), ay = py - V(g.ay);
        const V along = ax * V(g.ex) + ay * V(g.ey);
        const V across = ax * V(g.ey) - ay * V(g.ex);
        const V apart = simd::max(simd::abs(across), simd::max(simd::neg(along), along - V(g.ee))) / V(g.len);
        const V moves = (apart - gap) / stride;
        const V first = simd::select(close, simd::select(moves >= V(0.0), moves, V(0.0)), never);
        // Sub-step j has made j + 1 moves: due from sub-step ⌈first⌉ − 1, and one earlier for the roundings.
        const double from = std::floor(lowest(first)) - 2.0;
        if (from < static_cast<double>(n)) near.push_back({e, from > 0.0 ? static_cast<int>(from) : 0});
      }
    }
  }
  const V touch = V(r) + slack + slack;

  M run = live, goal = simd::both(live, simd::negate(live));
  for (int j = 0; j < n; ++j) {
    px = simd::select(run, px + mx, px);
    py = simd::select(run, py + my, py);
    M hit = flagged;
    for (const Near& e : near)
      if (j >= e.from) hit = simd::either(hit, near_edge(k.edges[e.edge], px, py, touch));
    hit = simd::both(hit, run);
    if (simd::any(hit)) {
      // pinball::bounce, lane by lane, for the flagged lanes.
      alignas(64) double bx[w], by[w], bvx[w], bvy[w], bmx[w], bmy[w], bh[w];
      simd::store(bx, px);
      simd::store(by, py);
      simd::store(bvx, vx);
      simd::store(bvy, vy);
      simd::store(bmx, mx);
      simd::store(bmy, my);
      simd::store(bh, simd::select(hit, V(1.0), V(0.0)));
      for (std::size_t i = 0; i < w; ++i) {
        if (bh[i] == 0.0) continue;
        Ball b{{bx[i], by[i]}, {bvx[i], bvy[i]}};
        if (bounce(t, b, j == n - 1) == 0) continue;
        bx[i] = b.p.x;
        by[i] = b.p.y;
        bvx[i] = b.v.x;
        bvy[i] = b.v.y;
        bmx[i] = b.v.x * r / 20.0;
        bmy[i] = b.v.y * r / 20.0;
      }
      px = simd::load<V>(bx);
      py = simd::load<V>(by);
      vx = simd::load<V>(bvx);
      vy = simd::load<V>(bvy);
      mx = simd::load<V>(bmx);
      my = simd::load<V>(bmy);
    }
    // pinball::in_target.
    const V dx = px - V(t.target.x), dy = py - V(t.target.y);
    const M arrived = simd::both(run, dx * dx + dy * dy < V(k.goal_below));
    goal = simd::either(goal, arrived);
    run = simd::both(run, simd::negate(arrived));
    if (!simd::any(run)) break;
  }

  // pinball::finish, on the lanes that missed the target.
  vx = simd::select(run, vx * V(ph.drag), vx);
  vy = simd::select(run, vy * V(ph.drag), vy);
  const M hi_x = px > V(1.0), lo_x = px<V(0.0), hi_y = py> V(1.0), lo_y = py < V(0.0);
  px = simd::select(run, simd::select(hi_x, V(0.95), simd::select(lo_x, V(0.05), px)), px);
  py = simd::select(run, simd::select(hi_y, V(0.95), simd::select(lo_y, V(0.05), py)), py);
  if (ph.bounds_stop) {
    const M stop = simd::both(run, simd::either(simd::either(hi_x, lo_x), simd::either(hi_y, lo_y)));
    vx = simd::select(stop, V(0.0), vx);
    vy = simd::select(stop, V(0.0), vy);
  }
  s = {px, py, vx, vy};
  return goal;
}

}  // namespace pinball::kernel
