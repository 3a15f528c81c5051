// The pinball plug-in (plugins/pinball): a reflection at a known angle, a corner hit, the goal, drag as the only loss
// of speed, the bounds check with its switch, table files, the lockstep kernel against the scalar reference bit for
// bit, and the task as the framework loads it.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>

#include "neuroevo/random.hpp"
#include "pinball_kernel.hpp"
#include "pinball_physics.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace pinball;

namespace {

// A table with one obstacle (or none), the target out of the way unless given.
Table table_with(std::vector<Vec> polygon, Vec target = {0.95, 0.95}, double target_radius = 0.01) {
  Table t;
  t.ball_radius = 0.02;
  t.target = target;
  t.target_radius = target_radius;
  t.starts = {{0.5, 0.5}};
  if (!polygon.empty()) {
    Polygon p;
    p.points = std::move(polygon);
    for (const Vec& v : p.points) {
      p.min_x = std::min(p.min_x, v.x);
      p.max_x = std::max(p.max_x, v.x);
      p.min_y = std::min(p.min_y, v.y);
      p.max_y = std::max(p.max_y, v.y);
    }
    t.polygons.push_back(p);
  }
  return t;
}

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

Table shipped(const std::string& name) {
  return parse_table(neuroevo::test::slurp(neuroevo::test::source_path("plugins/pinball/tables/" + name)), name);
}

// What the episodes of a comparison went through, counted on the scalar reference's path.
struct Seen {
  long decisions = 0, reflections = 0, corners = 0, several = 0, goals = 0;
  std::set<int> ends;    // the decisions at which episodes ended
  std::string mismatch;  // the first difference between the paths ("lane i, decision t: what"), if any
};

// How pinball::bounce will treat the ball of this sub-step: one polygon off one edge, one at a corner, or several.
void classify(const Table& t, const Ball& b, Seen& seen) {
  int polygons = 0, edges = 0;
  for (const Polygon& poly : t.polygons) {
    Vec effect;
    if (!collide(poly, b, t.ball_radius, effect)) continue;
    ++polygons;
    edges = 0;
    for (std::size_t j = 0; j < poly.points.size(); ++j)
      edges += line_intersect(b, t.ball_radius, poly.points[j], poly.points[(j + 1) % poly.points.size()]) ? 1 : 0;
  }
  if (polygons == 1) ++(edges == 1 ? seen.reflections : seen.corners);
  if (polygons > 1) ++seen.several;
}

// pinball::decide from its pieces, counting what happens (and checked against decide itself by the caller).
Decision counted_decide(const Table& t, const Physics& ph, Ball& b, int action, Seen& seen) {
  for (int j = 0; j < ph.substeps; ++j) {
    if (j == 0) push(ph, b, action);
    move(b, t.ball_radius);
    classify(t, b, seen);
    bounce(t, b, j == ph.substeps - 1);
    if (in_target(t, b)) return {kGoalReward, true};
  }
  finish(ph, b);
  return {action == 4 ? kNoneReward : kThrustReward, false};
}

// Free-space starts with random velocities, some close to the target, one at the table's start at rest.
std::vector<Ball> random_starts(const Table& t, std::size_t n, neuroevo::Rng& rng) {
  std::vector<Ball> starts{{t.starts.front(), {0.0, 0.0}}};
  while (starts.size() < n) {
    const bool near_target = starts.size() % 5 == 0;
    const Vec p = near_target ? Vec{t.target.x + rng.uniform(-0.15, 0.15), t.target.y + rng.uniform(-0.15, 0.15)}
                              : Vec{rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0)};
    if (is_free(t, p)) starts.push_back({p, {rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)}});
  }
  return starts;
}

// Runs one episode per start three ways in lockstep — kernel::decide_lanes on simd::Batch (kWidth lanes at a time,
// the lanes that have ended masked), on double (lane by lane), and pinball::decide — with random pushes (each held
// for 1 to 12 decisions) until the target or the lane's own cap (50 to 1000 decisions), and asserts after every
// decision that every lane's ball and goal agree bit for bit (the first difference is Seen::mismatch). `perturb`
// (lane, decision) changes one lane of the vector path by one ulp once, to show that the comparison catches it.
Seen compare_paths(const Table& t, const Physics& ph, std::vector<Ball> starts, std::uint64_t seed,
                   std::pair<std::size_t, int> perturb = {std::numeric_limits<std::size_t>::max(), 0}) {
  namespace simd = neuroevo::simd;
  constexpr std::size_t w = simd::kWidth;
  neuroevo::Rng rng(seed);
  const kernel::Plan plan = kernel::make_plan(t, ph);
  const std::size_t n = starts.size(), padded = (n + w - 1) / w * w;
  std::vector<double> px(padded, 0.0), py(padded, 0.0), vx(padded, 0.0), vy(padded, 0.0), live(padded, 0.0),
      act(padded, 4.0), goal(padded, 0.0);
  std::vector<Ball> one = starts, ref = starts;  // the V = double path and pinball::decide
  std::vector<int> cap(n), hold(n, 0), action(n, 4), steps(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    px[i] = starts[i].p.x;
    py[i] = starts[i].p.y;
    vx[i] = starts[i].v.x;
    vy[i] = starts[i].v.y;
    live[i] = 1.0;
    cap[i] = static_cast<int>(rng.between(50, 1000));
  }
  Seen seen;
  std::vector<kernel::Near> near;
  for (int decision = 1; std::count(live.begin(), live.end(), 1.0) > 0; ++decision) {
    for (std::size_t i = 0; i < n; ++i) {
      if (hold[i]-- <= 0) {
        action[i] = rng.bernoulli(0.2) ? 4 : static_cast<int>(rng.below(4));
        hold[i] = static_cast<int>(rng.between(0, 11));
      }
      act[i] = action[i];
    }
    for (std::size_t b = 0; b < padded; b += w) {
      const auto running = simd::load<simd::Batch>(&live[b]) > simd::Batch(0.0);
      kernel::Balls<simd::Batch> s{simd::load<simd::Batch>(&px[b]), simd::load<simd::Batch>(&py[b]),
                                   simd::load<simd::Batch>(&vx[b]), simd::load<simd::Batch>(&vy[b])};
      const auto g = kernel::decide_lanes(plan, s, simd::load<simd::Batch>(&act[b]), running, near);
      simd::store(&px[b], s.px);
      simd::store(&py[b], s.py);
      simd::store(&vx[b], s.vx);
      simd::store(&vy[b], s.vy);
      simd::store(&goal[b], simd::select(g, simd::Batch(1.0), simd::Batch(0.0)));
    }
    if (perturb.second == decision) vx[perturb.first] = std::nextafter(vx[perturb.first], 2.0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::string where = "lane " + std::to_string(i) + ", decision " + std::to_string(decision) + ": ";
      auto same = [&](const Ball& x, const Ball& y) {
        return bits(x.p.x) == bits(y.p.x) && bits(x.p.y) == bits(y.p.y) && bits(x.v.x) == bits(y.v.x) &&
               bits(x.v.y) == bits(y.v.y);
      };
      const Ball vector{{px[i], py[i]}, {vx[i], vy[i]}};
      if (live[i] == 0.0) {  // an ended lane keeps its ball
        if (!same(vector, ref[i])) seen.mismatch = where + "an ended lane's ball changed";
        if (!seen.mismatch.empty()) return seen;
        continue;
      }
      kernel::Balls<double> s{one[i].p.x, one[i].p.y, one[i].v.x, one[i].v.y};
      const bool g1 = kernel::decide_lanes(plan, s, static_cast<double>(action[i]), true, near);
      one[i] = {{s.px, s.py}, {s.vx, s.vy}};
      Ball counted = ref[i];
      const Decision d = decide(t, ph, ref[i], action[i]);
      const Decision c = counted_decide(t, ph, counted, action[i], seen);
      ++seen.decisions;
      if (!same(counted, ref[i]) || c.goal != d.goal || c.reward != d.reward)
        seen.mismatch = where + "the counted reference left decide";
      else if (!same(vector, ref[i]))
        seen.mismatch = where + "the vector path's ball differs";
      else if ((goal[i] != 0.0) != d.goal)
        seen.mismatch = where + "the vector path's goal differs";
      else if (!same(one[i], ref[i]))
        seen.mismatch = where + "the double path's ball differs";
      else if (g1 != d.goal)
        seen.mismatch = where + "the double path's goal differs";
      if (!seen.mismatch.empty()) return seen;
      ++steps[i];
      if (d.goal || steps[i] >= cap[i]) {
        live[i] = 0.0;
        seen.goals += d.goal ? 1 : 0;
        seen.ends.insert(steps[i]);
      }
    }
  }
  return seen;
}

}  // namespace

TEST(PinballPhysics, ABallMeetingAnEdgeAtAKnownAngleLeavesAtTheMirroredAngle) {
  // A slab whose top edge is y = 0.45; the ball comes down at 45° and leaves up at 45° with the same speed.
  const Table t = table_with({{0.1, 0.4}, {0.9, 0.4}, {0.9, 0.45}, {0.1, 0.45}});
  Ball b{{0.5, 0.475}, {0.5, -0.5}};
  const Decision d = decide(t, Physics{}, b, 4);
  EXPECT_FALSE(d.goal);
  EXPECT_EQ(d.reward, -1.0);
  EXPECT_NEAR(b.v.x, 0.5 * 0.995, 1e-12);
  EXPECT_NEAR(b.v.y, 0.5 * 0.995, 1e-12);
  EXPECT_GT(b.p.y, 0.47);  // it went back up
  // Off any edge the Java's angle construction is the mirror image 2(v·ê)ê − v: a ball just touching the middle of
  // the long side a–c of a rotated rectangle from outside, moving towards it.
  neuroevo::Rng rng(7);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi), len = rng.uniform(0.1, 0.4);
    const Vec a{0.5 - 0.5 * len * std::cos(angle), 0.5 - 0.5 * len * std::sin(angle)};
    const Vec c{0.5 + 0.5 * len * std::cos(angle), 0.5 + 0.5 * len * std::sin(angle)};
    const Vec u{std::cos(angle), std::sin(angle)};
    const Vec n{-u.y, u.x};  // the ball's side
    const Table one = table_with({a, c, c - n * 0.2, a - n * 0.2});
    Ball ball{Vec{0.5, 0.5} + n * 0.015, {rng.uniform(-1, 1), rng.uniform(-1, 1)}};
    if (dot(ball.v, n) >= 0) ball.v = {-ball.v.x, -ball.v.y};
    Vec effect;
    ASSERT_TRUE(collide(one.polygons[0], ball, 0.02, effect));
    const double vu = dot(ball.v, u);
    EXPECT_NEAR(effect.x, 2 * vu * u.x - ball.v.x, 1e-12);
    EXPECT_NEAR(effect.y, 2 * vu * u.y - ball.v.y, 1e-12);
    ++hits;
  }
  EXPECT_EQ(hits, 2000);
}

TEST(PinballPhysics, ACornerSendsTheBallStraightBack) {
  // Diagonally into the lower-left corner of a square: both edges are within the radius at once.
  const Table t = table_with({{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}});
  Ball b{{0.38, 0.38}, {0.5, 0.5}};
  decide(t, Physics{}, b, 4);
  EXPECT_NEAR(b.v.x, -0.5 * 0.995, 1e-15);
  EXPECT_NEAR(b.v.y, -0.5 * 0.995, 1e-15);
}

TEST(PinballPhysics, TheGoalEndsTheDecisionWithoutDrag) {
  // Towards a target 0.0495 away at a radius per decision: inside its radius 0.04 after 10 of the 20 sub-steps.
  const Table t = table_with({}, {0.5, 0.5}, 0.04);
  Ball b{{0.4505, 0.5}, {1.0, 0.0}};
  const Decision d = decide(t, Physics{}, b, 4);
  EXPECT_TRUE(d.goal);
  EXPECT_EQ(d.reward, 10000.0);
  EXPECT_EQ(b.v.x, 1.0);  // no drag on the goal decision
  EXPECT_NEAR(b.p.x, 0.4505 + 10 * 0.001, 1e-12);
}

TEST(PinballPhysics, WithoutThrustOrWallsOnlyDragTakesSpeed) {
  const Table t = table_with({});
  Ball b{{0.3, 0.4}, {0.1, 0.05}};
  Vec v = b.v;
  for (int k = 0; k < 25; ++k) {
    const Decision d = decide(t, Physics{}, b, 4);
    EXPECT_EQ(d.reward, -1.0);
    v = v * 0.995;
    ASSERT_EQ(b.v.x, v.x);
    ASSERT_EQ(b.v.y, v.y);
  }
  const double energy0 = 0.1 * 0.1 + 0.05 * 0.05;
  EXPECT_NEAR(dot(b.v, b.v) / energy0, std::pow(0.995, 50), 1e-12);
  // A thrust adds 0.2 to one component and the clip holds it at 1.
  Ball fast{{0.5, 0.5}, {0.95, 0.0}};
  const Decision d = decide(t, Physics{}, fast, 0);
  EXPECT_EQ(d.reward, -5.0);
  EXPECT_EQ(fast.v.x, 0.995);
}

TEST(PinballPhysics, TheBoundsCheckPutsTheBallBackAndStopsItUnlessSwitchedOff) {
  const Table t = table_with({});
  Ball b{{0.99, 0.5}, {1.0, 0.0}};
  decide(t, Physics{}, b, 4);
  EXPECT_EQ(b.p.x, 0.95);
  EXPECT_EQ(b.v.x, 0.0);
  Physics rlpy;
  rlpy.bounds_stop = false;
  Ball c{{0.99, 0.5}, {1.0, 0.0}};
  decide(t, rlpy, c, 4);
  EXPECT_EQ(c.p.x, 0.95);
  EXPECT_EQ(c.v.x, 0.995);
}

TEST(PinballKernel, EveryLaneEqualsTheScalarReferenceBitForBit) {
  neuroevo::Rng rng(5);
  Seen all;
  auto check = [&](const Table& t, const Physics& ph, const std::vector<Ball>& starts, const char* what) {
    SCOPED_TRACE(what);
    const Seen s = compare_paths(t, ph, starts, rng.next());
    EXPECT_EQ(s.mismatch, "");
    EXPECT_GT(s.reflections, 0);
    EXPECT_GT(s.goals, 0);
    EXPECT_GT(s.ends.size(), starts.size() / 2);  // lanes end at many different decisions
    all.decisions += s.decisions;
    all.reflections += s.reflections;
    all.corners += s.corners;
    all.several += s.several;
    all.goals += s.goals;
  };
  const Table simple = shipped("pinball_simple_single.cfg"), hard = shipped("pinball_hard_single.cfg");
  check(simple, Physics{}, random_starts(simple, 165, rng), "simple table");
  check(hard, Physics{}, random_starts(hard, 165, rng), "hard table");
  Physics rlpy;  // dotRL's sub-steps, rlpy's clip and bounds rule
  rlpy.substeps = 19;
  rlpy.velocity_clip = 2.0;
  rlpy.bounds_stop = false;
  check(simple, rlpy, random_starts(simple, 43, rng), "substeps 19, clip 2, no stop");
  // Lanes outside the filter's range (a start at x = 2·10⁶: flagged every sub-step until the bounds check puts the
  // ball back), and a table outside it (a far polygon: every lane flagged), with a repeated point.
  std::vector<Ball> far = random_starts(simple, 21, rng);
  far[3].p = {2e6, 0.5};
  far[4].p = {0.5, -3e6};
  check(simple, Physics{}, far, "starts beyond 10^6");
  Table odd = simple;
  odd.polygons[4].points.insert(odd.polygons[4].points.begin() + 2, odd.polygons[4].points[2]);
  Table flagged = odd;
  flagged.polygons.push_back(flagged.polygons[4]);
  for (Vec& p : flagged.polygons.back().points) p.x += 2e6;
  EXPECT_TRUE(kernel::make_plan(flagged, Physics{}).flag_all);
  EXPECT_FALSE(kernel::make_plan(odd, Physics{}).flag_all);
  check(odd, Physics{}, random_starts(odd, 21, rng), "a repeated point");
  check(flagged, Physics{}, random_starts(flagged, 21, rng), "a table beyond 10^6");
  EXPECT_GT(all.decisions, 150000);
  EXPECT_GT(all.corners, 0);
  EXPECT_GT(all.several, 0);
  std::cout << "[ compared ] " << all.decisions << " decisions: " << all.reflections << " reflections, " << all.corners
            << " corners, " << all.several << " sub-steps hitting several polygons, " << all.goals << " goals\n";
}

TEST(PinballKernel, TheComparisonCatchesOneChangedLane) {
  // One ulp in one lane's ẋ at one decision, on the vector path only.
  const Table simple = shipped("pinball_simple_single.cfg");
  neuroevo::Rng rng(9);
  const auto starts = random_starts(simple, 20, rng);
  EXPECT_EQ(compare_paths(simple, Physics{}, starts, 3).mismatch, "");
  EXPECT_EQ(compare_paths(simple, Physics{}, starts, 3, {11, 7}).mismatch,
            "lane 11, decision 7: the vector path's ball differs");
}

TEST(PinballKernel, TheTargetThresholdIsTheSquareRootTest) {
  // sqrt(x) < R exactly when x < sqrt_at_least(R), checked around the threshold and R² for many radii.
  neuroevo::Rng rng(3);
  for (int i = 0; i < 2000; ++i) {
    const double radius = i == 0 ? 0.04 : std::exp(rng.uniform(-20.0, 20.0));
    const double below = kernel::sqrt_at_least(radius);
    EXPECT_GE(std::sqrt(below), radius);
    for (const double c : {below, radius * radius}) {
      double x = c;
      for (int k = 0; k < 4; ++k) x = std::nextafter(x, 0.0);
      for (int k = 0; k < 8; ++k, x = std::nextafter(x, 1e300)) ASSERT_EQ(std::sqrt(x) < radius, x < below) << x;
    }
  }
}

TEST(PinballTable, FilesParseAndBadOnesNameTheLine) {
  const Table t = parse_table(
      "ball 0.02\ntarget 0.9 0.2 0.04\nstart 0.2 0.9 0.3 0.8\n# a comment\n"
      "polygon 0 0 0 0.01 1 0.01 1 0\n",
      "t.cfg");
  EXPECT_EQ(t.ball_radius, 0.02);
  EXPECT_EQ(t.starts.size(), 2u);
  ASSERT_EQ(t.polygons.size(), 1u);
  EXPECT_EQ(t.polygons[0].max_x, 1.0);
  EXPECT_THROW(parse_table("target 0.9 0.2 0.04\nstart 0.2 0.9\n", "t.cfg"), std::invalid_argument);
  try {
    parse_table("ball 0.02\ntarget 0.9 0.2 0.04\nstart 0.2 0.9\npolygon 0 0 x 1 1 0\n", "t.cfg");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "t.cfg:4: 'x' is not a number");
  }
}

TEST(PinballTask, TablesStartsAndTheTestGrid) {
  const auto simple = neuroevo::test::make_task("pinball");
  ASSERT_EQ(simple->starts()->test_points().size(), 1u);
  EXPECT_EQ(simple->success_point()->values, (std::vector<double>{0.2, 0.9}));
  const auto hard = neuroevo::test::make_task("pinball", {{"table", {"hard", "t"}}});
  EXPECT_EQ(hard->success_point()->values, (std::vector<double>{0.055, 0.95}));
  const auto random = neuroevo::test::make_task("pinball", {{"starts", {"random", "t"}}});
  const auto grid = random->starts()->test_points();
  EXPECT_EQ(grid.size(), 67u);  // the obstacles and the walls cover 33 of the 100 cell centres
  const Table file = parse_table(
      neuroevo::test::slurp(neuroevo::test::source_path("plugins/pinball/tables/pinball_simple_single.cfg")), "simple");
  for (const auto& g : grid) EXPECT_TRUE(is_free(file, {g.values[0], g.values[1]}));
  EXPECT_FALSE(is_free(file, {0.5, 0.82}));  // inside the third obstacle, away from its edges
  // A start the task reaches the target from by pushing towards it: the ball just left of the simple table's target.
  neuroevo::Rng rng(2);
  const auto p = random->starts()->initial_point(rng);
  EXPECT_EQ(p.values.size(), 2u);
  const auto r = neuroevo::test::run_cli({"--plugin", neuroevo::test::plugin_path("pinball").string(), "simulate",
                                          "--task", "pinball", "--start", "0.84,0.2", "--actions", "-"},
                                         "0\n0\n0\n0\n0\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "step,x,y,xdot,ydot,action,reward,return,fitness,goal");
  EXPECT_NE(r.out.find(",10000,"), std::string::npos) << r.out;  // the goal within five pushes
  const auto missing =
      neuroevo::test::run_cli({"--plugin", neuroevo::test::plugin_path("pinball").string(), "simulate", "--task",
                               "pinball", "--set", "table=/nonexistent.cfg", "--start", "0.5,0.5", "--actions", "-"},
                              "4\n");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("table '/nonexistent.cfg' is neither simple, hard nor a readable file"), std::string::npos)
      << missing.err;
}

TEST(PinballTask, TheLockstepBatchEqualsTheScalarReference) {
  // The plug-in's EpisodeBatch on 37 lanes (four registers and a part) against pinball::decide lane by lane, with the
  // task's bookkeeping: the ball, action, reward, return, fitness and goal of every lane after every decision, the
  // active lanes and the outcomes.
  for (const char* name : {"simple", "hard"}) {
    SCOPED_TRACE(name);
    const auto task = neuroevo::test::make_task("pinball", {{"table", {name, "t"}}, {"max_steps", {"400", "t"}}});
    const Table t = shipped(std::string("pinball_") + name + "_single.cfg");
    neuroevo::Rng rng(17);
    const auto balls = random_starts(t, 37, rng);
    std::vector<neuroevo::Point> points;
    for (const Ball& b : balls) points.push_back(neuroevo::Point{{b.p.x, b.p.y, b.v.x, b.v.y}});
    points[1].values.resize(2);  // a start at rest given as x, y
    const auto batch = task->start(points);
    struct Ref {
      Ball ball;
      int steps = 0;
      double ret = 0.0, closest = 0.0, fitness = 0.0;
      bool goal = false, active = true;
    };
    auto distance = [&](const Ball& b) { return std::sqrt(dot(b.p - t.target, b.p - t.target)); };
    std::vector<Ref> ref(balls.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
      ref[i].ball = i == 1 ? Ball{balls[i].p, {0.0, 0.0}} : balls[i];
      ref[i].closest = distance(ref[i].ball);
    }
    std::vector<int> action(balls.size(), 4);
    int goals = 0;
    for (int decision = 1; batch->any_active(); ++decision) {
      for (std::size_t i = 0; i < action.size(); ++i)
        if (rng.bernoulli(0.15)) action[i] = static_cast<int>(rng.below(5));
      batch->step(neuroevo::test::discrete_actions(task->action_space(), action));
      for (std::size_t i = 0; i < ref.size(); ++i) {
        Ref& r = ref[i];
        if (r.active) {
          const Decision d = decide(t, Physics{}, r.ball, action[i]);
          ++r.steps;
          r.ret += d.reward;
          r.closest = std::min(r.closest, distance(r.ball));
          r.goal = d.goal;
          r.fitness =
              d.goal ? 0.5 + 0.5 * (1.0 - r.steps / 400.0) : 0.5 * std::max(0.0, 1.0 - r.closest / std::sqrt(2.0));
          r.active = !d.goal && r.steps < 400;
          goals += d.goal ? 1 : 0;
        }
        std::array<double, 9> info{};
        batch->info(static_cast<int>(i), info);
        const std::array<double, 9> want{r.ball.p.x, r.ball.p.y, r.ball.v.x, r.ball.v.y,        0.0,
                                         0.0,        r.ret,      r.fitness,  r.goal ? 1.0 : 0.0};
        for (const int c : {0, 1, 2, 3, 6, 7, 8})
          ASSERT_EQ(bits(info[c]), bits(want[c])) << "lane " << i << ", decision " << decision << ", column " << c;
        ASSERT_EQ(batch->active()[i] != 0, r.active) << "lane " << i << ", decision " << decision;
      }
    }
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const auto o = batch->outcome(static_cast<int>(i));
      EXPECT_EQ(bits(o.fitness), bits(ref[i].fitness));
      EXPECT_EQ(o.solved, ref[i].goal);
      EXPECT_EQ(o.steps, ref[i].steps);
    }
    EXPECT_GT(goals, 0);
  }
}
