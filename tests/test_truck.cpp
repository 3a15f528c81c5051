// The truck backer-upper plug-in (plugins/truck_reversal): its kinematics against independent forms of the same
// equations, the small-step limits, docking, jackknife and leaving the yard, the scalar and vector paths bit for bit,
// and the task as the framework loads it.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>
#include <set>
#include <span>

#include "neuroevo/random.hpp"
#include "neuroevo/trajectory.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"
#include "truck_kernel.hpp"

using namespace neuroevo;
namespace tk = truck::kernel;

namespace {

const tk::Geometry kKoza{0.2, 6.0, 14.0, 70.0 * std::numbers::pi / 180.0};
const tk::Rules kRules{0.1, std::numbers::pi / 2, 200.0, 100.0};

tk::StateV<double> step(const tk::StateV<double>& s, double u, const tk::Geometry& g = kKoza) {
  return tk::back_up(g, s, u);
}

// One episode of the loaded task from `start` with a constant steering.
Outcome drive(const Task& task, const Point& start, double u) {
  Outcome out;
  trajectory(
      task, start,
      [&](const EpisodeBatch&, ActionBatch& a) {
        a.values(0, 0) = u;
        return true;
      },
      &out);
  return out;
}

}  // namespace

TEST(TruckKernel, OneDecisionByHandAndByTheEquivalentForms) {
  // Straight back from (50, 0) with the cab in line: 0.2 towards the dock, no turn.
  auto s = step({50.0, 0.0, 0.0, 0.0}, 0.0);
  EXPECT_DOUBLE_EQ(s.x, 49.8);
  EXPECT_EQ(s.y, 0.0);
  EXPECT_EQ(s.tt, 0.0);
  EXPECT_EQ(s.tc, 0.0);
  // Steering 30°: the rear moves 0.2 cos 30°, the cab turns by −atan(0.2 sin 30° / 6), the trailer not yet.
  const double u = std::numbers::pi / 6;
  s = step({50.0, 0.0, 0.0, 0.0}, u);
  EXPECT_NEAR(s.x, 50.0 - 0.2 * std::sqrt(3.0) / 2, 1e-14);
  EXPECT_NEAR(s.tc, -std::atan(0.1 / 6.0), 1e-15);
  EXPECT_EQ(s.tt, 0.0);
  // Any state: θc' = θc − atan(r sin u / dc) and θt' = θt − atan(C / ds), C = r cos u sin(θc − θt).
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const tk::StateV<double> a{rng.uniform(0, 200), rng.uniform(-100, 100), rng.uniform(-1.5, 1.5),
                               rng.uniform(-1.5, 1.5)};
    const double v = rng.uniform(-1.2, 1.2);
    const auto b = step(a, v);
    const double c = 0.2 * std::cos(v) * std::sin(a.tc - a.tt);
    EXPECT_NEAR(b.tc, a.tc - std::atan(0.2 * std::sin(v) / 6.0), 1e-13);
    EXPECT_NEAR(b.tt, a.tt - std::atan(c / 14.0), 1e-13);
    EXPECT_NEAR(b.x, a.x - 0.2 * std::cos(v) * std::cos(a.tc - a.tt) * std::cos(a.tt), 1e-12);
  }
}

TEST(TruckKernel, SmallStepsFollowTheDifferentialEquations) {
  // As r → 0 the changes per unit distance are the kinematic derivatives:
  //   dx/ds = −cos u cos(θc − θt) cos θt, dθc/ds = −sin u / dc, dθt/ds = −cos u sin(θc − θt) / ds.
  const tk::StateV<double> a{80.0, -20.0, 0.4, 0.9};
  const double u = -0.6, r = 1e-7;
  tk::Geometry g = kKoza;
  g.r = r;
  const auto b = step(a, u, g);
  EXPECT_NEAR((b.x - a.x) / r, -std::cos(u) * std::cos(a.tc - a.tt) * std::cos(a.tt), 1e-6);
  EXPECT_NEAR((b.y - a.y) / r, -std::cos(u) * std::cos(a.tc - a.tt) * std::sin(a.tt), 1e-6);
  EXPECT_NEAR((b.tc - a.tc) / r, -std::sin(u) / 6.0, 1e-6);
  EXPECT_NEAR((b.tt - a.tt) / r, -std::cos(u) * std::sin(a.tc - a.tt) / 14.0, 1e-6);
  // Steering beyond ±70° is clipped.
  EXPECT_EQ(step(a, 3.0).tc, step(a, kKoza.max_steer).tc);
}

TEST(TruckKernel, DockingJackknifeAndTheYard) {
  auto v = tk::judge(kRules, tk::StateV<double>{0.2, 0.1, 0.05, 0.0});
  EXPECT_TRUE(v.docked);  // 0.04 + 0.01 + 0.0025 < 0.1
  v = tk::judge(kRules, tk::StateV<double>{0.3, 0.1, 0.0, 0.0});
  EXPECT_FALSE(v.docked);  // 0.1 is not below 0.1
  v = tk::judge(kRules, tk::StateV<double>{50.0, 0.0, 0.2, 0.2 + 1.58});
  EXPECT_TRUE(v.jackknifed);  // 1.58 rad > 90°
  v = tk::judge(kRules, tk::StateV<double>{50.0, 0.0, 3.0, -3.0});
  EXPECT_FALSE(v.jackknifed);  // θc − θt = −6 wraps to 0.28
  EXPECT_TRUE(tk::judge(kRules, tk::StateV<double>{-0.01, 0.0, 0.0, 0.0}).outside);
  EXPECT_TRUE(tk::judge(kRules, tk::StateV<double>{50.0, 100.5, 0.0, 0.0}).outside);
  EXPECT_FALSE(tk::judge(kRules, tk::StateV<double>{200.0, -100.0, 0.0, 0.0}).outside);
}

TEST(TruckKernel, EveryVectorLaneEqualsTheScalarPathBitForBit) {
  Rng rng(11);
  constexpr std::size_t w = simd::kWidth;
  for (int i = 0; i < 2000; ++i) {
    alignas(64) double x[w], y[w], tt[w], tc[w], u[w];
    for (std::size_t k = 0; k < w; ++k) {
      x[k] = rng.uniform(0, 200);
      y[k] = rng.uniform(-100, 100);
      tt[k] = rng.uniform(-3.1, 3.1);
      tc[k] = rng.uniform(-3.1, 3.1);
      u[k] = rng.uniform(-1.5, 1.5);
    }
    const tk::StateV<simd::Batch> s{simd::load<simd::Batch>(x), simd::load<simd::Batch>(y), simd::load<simd::Batch>(tt),
                                    simd::load<simd::Batch>(tc)};
    const auto n = tk::back_up(kKoza, s, simd::load<simd::Batch>(u));
    const auto v = tk::judge(kRules, n);
    alignas(64) double nx[w], ny[w], ntt[w], ntc[w], err[w];
    simd::store(nx, n.x);
    simd::store(ny, n.y);
    simd::store(ntt, n.tt);
    simd::store(ntc, n.tc);
    simd::store(err, v.error);
    for (std::size_t k = 0; k < w; ++k) {
      const auto e = step({x[k], y[k], tt[k], tc[k]}, u[k]);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(nx[k]), std::bit_cast<std::uint64_t>(e.x));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(ny[k]), std::bit_cast<std::uint64_t>(e.y));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(ntt[k]), std::bit_cast<std::uint64_t>(e.tt));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(ntc[k]), std::bit_cast<std::uint64_t>(e.tc));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(err[k]), std::bit_cast<std::uint64_t>(tk::judge(kRules, e).error));
    }
  }
}

TEST(TruckTask, EpisodesEndAsTheRulesSayAndScoreInOrder) {
  const auto task = test::make_task("truck_reversal");
  ASSERT_EQ(task->action_space(), ActionSpace::box({-70.0 * std::numbers::pi / 180}, {70.0 * std::numbers::pi / 180}));
  ASSERT_EQ(task->starts()->test_points().size(), 8u);  // Koza's cases
  // Straight back from x = 1: 0.8, 0.6, 0.4, then 0.2 is within the tolerance: docked at decision 4.
  const Outcome docked = drive(*task, Point{{1.0, 0.0, 0.0, 0.0}}, 0.0);
  EXPECT_TRUE(docked.solved);
  EXPECT_EQ(docked.steps, 4);
  EXPECT_DOUBLE_EQ(docked.fitness, 0.5 + 0.5 * (1.0 - 4.0 / 3000.0));
  // Past the dock wall at y = 50: out of the yard at decision 1, not docked, scored by its distance.
  const Outcome out = drive(*task, Point{{0.1, 50.0, 0.0, 0.0}}, 0.0);
  EXPECT_FALSE(out.solved);
  EXPECT_EQ(out.steps, 1);
  EXPECT_NEAR(out.fitness, 0.5 / (1.0 + std::hypot(0.1, 50.0) / 10.0), 1e-12);
  // Hard steering from a bent start jackknifes within a few decisions; a far start that never docks runs to the limit.
  const Outcome bent = drive(*task, Point{{100.0, 0.0, 0.0, 1.5}}, -1.2);
  EXPECT_FALSE(bent.solved);
  EXPECT_LT(bent.steps, 50);
  const auto limited = test::make_task("truck_reversal", {{"max_steps", {"40", "t"}}});
  EXPECT_EQ(drive(*limited, Point{{100.0, 0.0, 0.0, 0.0}}, 0.0).steps, 40);
  EXPECT_LT(drive(*limited, Point{{100.0, 0.0, 0.0, 0.0}}, 0.0).fitness, 0.5);  // close, never as good as docked
  const auto uniform = test::make_task("truck_reversal", {{"starts", {"uniform", "t"}}});
  EXPECT_EQ(uniform->starts()->test_points().size(), 100u);
}

TEST(TruckTask, SimulateNamesTheStateColumnsAndTakesThreeOrFourStartValues) {
  const auto r = test::run_cli({"--plugin", test::plugin_path("truck_reversal").string(), "simulate", "--task",
                                "truck_reversal", "--start", "1,0,0", "--actions", "-"},
                               "0\n0\n0\n0\n0\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "step,x,y,theta_trailer,theta_cab,action,error,fitness,end");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 5);  // header and 4 decisions: docked at the 4th
  const auto bad = test::run_cli({"--plugin", test::plugin_path("truck_reversal").string(), "simulate", "--task",
                                  "truck_reversal", "--start", "1,0", "--actions", "-"},
                                 "0\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("a start is x, y, θt and θc (or x, y, θt), not 2 values"), std::string::npos) << bad.err;
}

TEST(TruckTask, TestGridCoverageIsMeasuredInGridSteps) {
  // The distance is in steps of the test grid, and a start is covered within half a step: the grid covers itself
  // wholly, one grid start covers only itself, a start 0.6 steps off the grid none, and one half way between two
  // columns both.
  const auto task = test::make_task("truck_reversal", {{"starts", {"uniform", "t"}}});
  const Starts& starts = *task->starts();
  const auto grid = starts.test_points();
  ASSERT_EQ(grid.size(), 100u);
  EXPECT_DOUBLE_EQ(*test_coverage(starts, grid), 1.0);
  const std::vector<Point> one{grid[37]};
  EXPECT_DOUBLE_EQ(*test_coverage(starts, one), 0.01);
  EXPECT_DOUBLE_EQ(starts.distance(grid[0], grid[25]), 1.0);  // the next column of x: 25 m
  Point outside = grid[0];                                    // x = 25, y = −60 (the first row), θt = −90°
  outside.values[1] -= 0.6 * 30.0;  // 0.6 steps beyond the first row: no grid start within half a step
  const std::vector<Point> off{outside};
  EXPECT_DOUBLE_EQ(*test_coverage(starts, off), 0.0);
  Point midway = grid[0];
  midway.values[0] += 12.5;  // half way to the next column of x: exactly half a step from two grid starts
  const std::vector<Point> mid{midway};
  EXPECT_DOUBLE_EQ(*test_coverage(starts, mid), 0.02);
  // The cab's angle to the trailer counts, not the cab's angle twice.
  Point turned = grid[0];
  turned.values[2] += std::numbers::pi / 4;
  turned.values[3] += std::numbers::pi / 4;
  EXPECT_DOUBLE_EQ(starts.distance(grid[0], turned), 1.0);
}

TEST(TruckTask, BearingObservationIsTheDocksBearingFromTheTrailersRear) {
  // observe_bearing: a fifth observation, the angle from the trailer's backing direction (−cos θt, −sin θt) to the
  // dock as seen from the rear (−x, −y), over π. By hand at four starts, then after every decision of random episodes
  // it is the angle between those two vectors (an independent form), and the episodes are those without it.
  const auto plain = test::make_task("truck_reversal", {{"starts", {"uniform", "t"}}});
  const auto task =
      test::make_task("truck_reversal", {{"starts", {"uniform", "t"}}, {"observe_bearing", {"true", "t"}}});
  EXPECT_EQ(plain->observation_size(), 4);
  ASSERT_EQ(task->observation_size(), 5);
  EXPECT_EQ(task->observation_names().back(), "dock_bearing/pi");
  const double q = std::numbers::pi / 4;
  std::vector<Point> starts{
      {{50.0, 0.0, 0.0, 0.0}}, {{50.0, 50.0, 0.0, 0.0}}, {{50.0, 50.0, q, q}}, {{50.0, -50.0, 2 * q, 2 * q}}};
  const std::vector<double> by_hand{0.0, 0.25, 0.0, -0.75};
  Rng rng(7);
  for (int k = 0; k < 12; ++k) {
    const double t = rng.uniform(-1.5, 1.5);
    starts.push_back({{rng.uniform(20, 100), rng.uniform(-60, 60), t, t + rng.uniform(-0.5, 0.5)}});
  }
  auto with = task->start(starts);
  auto without = plain->start(starts);
  for (std::size_t k = 0; k < by_hand.size(); ++k)
    EXPECT_NEAR(with->observations()(static_cast<Eigen::Index>(k), 4), by_hand[k], 1e-15) << k;
  ActionBatch steer(task->action_space(), static_cast<int>(starts.size()));
  std::vector<double> state(8);
  int compared = 0;
  for (int decision = 0; decision < 400 && with->any_active(); ++decision) {
    for (Eigen::Index i = 0; i < steer.values.rows(); ++i) steer.values(i, 0) = rng.uniform(-0.6, 0.6);
    with->step(steer);
    without->step(steer);
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(starts.size()); ++i) {
      ASSERT_EQ(with->active()[static_cast<std::size_t>(i)], without->active()[static_cast<std::size_t>(i)]);
      if (with->active()[static_cast<std::size_t>(i)] == 0) continue;
      const auto& o = with->observations();
      for (Eigen::Index j = 0; j < 4; ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(o(i, j)), std::bit_cast<std::uint64_t>(without->observations()(i, j)));
      with->info(static_cast<int>(i), state);
      const double bx = -std::cos(state[2]), by = -std::sin(state[2]);
      const double dx = -state[0], dy = -state[1];
      const double angle = std::atan2(bx * dy - by * dx, bx * dx + by * dy);
      ASSERT_NEAR(o(i, 4), angle / std::numbers::pi, 1e-12) << "lane " << i << ", decision " << decision;
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
}

TEST(TruckTask, LanesOfABatchWhoseEpisodesEndApartAreTheEpisodesRunAlone) {
  // A batch moves its running lanes together as others end (compaction): every lane's state after every decision,
  // its reward and its outcome must still be those of the same episode run as a batch of one, bit for bit.
  const auto task =
      test::make_task("truck_reversal", {{"starts", {"uniform", "t"}}, {"observe_bearing", {"true", "t"}}});
  const auto grid = task->starts()->test_points();
  std::vector<Point> starts;
  std::vector<double> steering;
  for (std::size_t k = 0; k < 60; ++k) {
    starts.push_back(grid[(k * 37) % grid.size()]);
    const double golden = 0.6180339887498949 * static_cast<double>(k);
    steering.push_back(1.2 * (golden - std::floor(golden) - 0.5));  // constant, in ±0.6 rad
  }
  const auto lanes = static_cast<int>(starts.size());
  auto together = task->start(starts);
  ActionBatch actions(task->action_space(), lanes);
  for (int i = 0; i < lanes; ++i) actions.values(i, 0) = steering[static_cast<std::size_t>(i)];
  std::vector<std::vector<std::array<double, 6>>> seen(starts.size());  // x, y, θt, θc, observation 4, reward
  std::vector<double> info(8);
  while (together->any_active()) {
    std::vector<std::uint8_t> moving(together->active().begin(), together->active().end());
    together->step(actions);
    for (int i = 0; i < lanes; ++i) {
      if (moving[static_cast<std::size_t>(i)] == 0) continue;
      together->info(i, info);
      seen[static_cast<std::size_t>(i)].push_back(
          {info[0], info[1], info[2], info[3], together->observations()(i, 4), together->last_reward(i)});
    }
  }
  std::set<std::size_t> lengths;
  for (int i = 0; i < lanes; ++i) {
    const auto u = static_cast<std::size_t>(i);
    auto alone = task->start(std::span(starts).subspan(u, 1));
    ActionBatch one(task->action_space(), 1);
    one.values(0, 0) = steering[u];
    std::size_t t = 0;
    while (alone->any_active()) {
      alone->step(one);
      alone->info(0, info);
      ASSERT_LT(t, seen[u].size()) << "lane " << i;
      const std::array<double, 6> now{
          info[0], info[1], info[2], info[3], alone->observations()(0, 4), alone->last_reward(0)};
      for (std::size_t j = 0; j < now.size(); ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(now[j]), std::bit_cast<std::uint64_t>(seen[u][t][j]))
            << "lane " << i << ", decision " << t + 1 << ", value " << j;
      ++t;
    }
    EXPECT_EQ(t, seen[u].size()) << "lane " << i;
    const Outcome a = alone->outcome(0), b = together->outcome(i);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.solved, b.solved);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.fitness), std::bit_cast<std::uint64_t>(b.fitness));
    lengths.insert(t);
  }
  EXPECT_GT(lengths.size(), 20U);  // the episodes really end apart
  EXPECT_LT(*lengths.begin() * 3, *lengths.rbegin());
}
