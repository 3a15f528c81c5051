// The Acrobot handstand tasks (docs/design.md §3): physics, reward, capture region, point routines, test set,
// trajectories.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>
#include <sstream>

#include "acrobot/acrobot_task.hpp"
#include "neuroevo/point_population.hpp"
#include "neuroevo/trajectory.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace neuroevo;
using namespace neuroevo::acrobot;

namespace {

constexpr double kPi = std::numbers::pi;

AcrobotTask make_task(const std::string& name, const GivenValues& given = {}) {
  return AcrobotTask(dynamic_cast<const AcrobotTask&>(*test::make_task(name, given)).settings());
}

const Physics kPhysics = defaults().physics;
const CaptureRegion kRegion = defaults().region;

ActionBatch actions_of(const std::vector<int>& index) {
  return test::discrete_actions(ActionSpace::discrete({-1.0, 0.0, 1.0}), index);
}

State integrate(const Physics& p, State s, double tau, double h, int steps) {
  for (int i = 0; i < steps; ++i) s = rk4_step(p, s, tau, h);
  return s;
}

double distance(const State& a, const State& b) {
  double d = 0;
  for (std::size_t i = 0; i < 4; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

}  // namespace

TEST(AcrobotPhysics, HangingAtRestIsAnEquilibrium) {
  const Physics p = kPhysics;
  const State s = decide(p, {kHanging, 0.0, 0.0, 0.0}, 0.0);
  EXPECT_NEAR(s[0], kHanging, 1e-12);
  EXPECT_NEAR(s[1], 0.0, 1e-12);
  EXPECT_NEAR(s[2], 0.0, 1e-12);
  EXPECT_NEAR(s[3], 0.0, 1e-12);
}

TEST(AcrobotPhysics, TorqueAcceleratesTheJointsInOppositeSenses) {
  // From rest hanging down, +1 torque at the waist: ds/dt at t = 0 has θ̈2 > 0 and θ̈1 < 0 (reaction on link 1).
  const Physics p = kPhysics;
  const State d = derivatives(p, {kHanging, 0.0, 0.0, 0.0}, 1.0);
  // Hand-computed: d1 = 0.25 + (1 + 0.25 + 1) + 2 = 4.5, d2 = 0.25 + 0.5 + 1 = 1.75, φ = 0 (cos 3π/2 = 0),
  // θ̈2 = 1 / (0.25 + 1 − 1.75²/4.5) = 1 / 0.569444 = 1.756098, θ̈1 = −1.75 θ̈2 / 4.5 = −0.682927.
  EXPECT_NEAR(d[3], 1.0 / (1.25 - 1.75 * 1.75 / 4.5), 1e-12);
  EXPECT_NEAR(d[2], -1.75 * d[3] / 4.5, 1e-12);
  EXPECT_NEAR(d[3], 1.756098, 1e-6);
}

TEST(AcrobotPhysics, EnergyIsConservedWithoutTorque) {
  // 200 decisions (40 s) from a large swing: RK4 at dt = 0.05 keeps the total energy within 2e-3 J of its start value
  // (measured: max drift 1.01e-3 J, while about 10 J move between kinetic and potential energy).
  const Physics p = kPhysics;
  State s{kHanging + 1.2, 0.8, 0.0, 0.0};
  const double e0 = energy(p, s);
  double max_drift = 0.0;
  double max_kinetic_share = 0.0;
  for (int t = 0; t < 200; ++t) {
    s = decide(p, s, 0.0);
    max_drift = std::max(max_drift, std::abs(energy(p, s) - e0));
    max_kinetic_share = std::max(max_kinetic_share, std::abs(s[2]) + std::abs(s[3]));
  }
  EXPECT_LT(max_drift, 2e-3);
  EXPECT_GT(max_kinetic_share, 1.0);  // the system really moved
  // With torque the energy changes: the conservation above is not vacuous.
  State driven{kHanging, 0.0, 0.0, 0.0};
  for (int t = 0; t < 20; ++t) driven = decide(p, driven, (t / 4) % 2 == 0 ? 1.0 : -1.0);
  EXPECT_GT(std::abs(energy(p, driven) - energy(p, {kHanging, 0.0, 0.0, 0.0})), 0.1);
}

TEST(AcrobotPhysics, Rk4ErrorShrinksWithTheFourthPowerOfTheStep) {
  const Physics p = kPhysics;
  const State s0{kHanging + 1.0, 0.5, 0.3, -0.2};
  const double T = 2.0;
  const State reference = integrate(p, s0, 0.5, T / 25600, 25600);
  const double e1 = distance(integrate(p, s0, 0.5, 0.1, 20), reference);
  const double e2 = distance(integrate(p, s0, 0.5, 0.05, 40), reference);
  const double e3 = distance(integrate(p, s0, 0.5, 0.025, 80), reference);
  // Halving h divides the global error by 2^4 = 16 for a fourth-order method (Euler would give 2).
  EXPECT_NEAR(e1 / e2, 16.0, 3.0);
  EXPECT_NEAR(e2 / e3, 16.0, 3.0);
  EXPECT_LT(e2, 1e-3);
}

TEST(AcrobotReward, TermsAtHandComputedStates) {
  const CaptureRegion region = kRegion;
  // Upright at rest, after 10 decisions of 200: F_p = 1, F_v = 1, F_d = 190/200.
  auto r = reward_terms(region, DurationReward::Faster, {kPi / 2, 0.0, 0.0, 0.0}, 10, 200);
  EXPECT_DOUBLE_EQ(r.fp, 1.0);
  EXPECT_DOUBLE_EQ(r.fv, 1.0);
  EXPECT_DOUBLE_EQ(r.fd, 0.95);
  EXPECT_DOUBLE_EQ(r.reward, (1.0 + 1.0 + 0.95) / 3.0);
  EXPECT_TRUE(r.in_capture);
  // As printed: F_d = t_s / D_max.
  r = reward_terms(region, DurationReward::AsPrinted, {kPi / 2, 0.0, 0.0, 0.0}, 10, 200);
  EXPECT_DOUBLE_EQ(r.fd, 0.05);
  // Hanging: feet at the bottom, F_p = (−1 − 1 + 2)/4 = 0.
  r = reward_terms(region, DurationReward::Faster, {kHanging, 0.0, 0.0, 0.0}, 1, 200);
  EXPECT_NEAR(r.fp, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.fv, 0.0);
  EXPECT_FALSE(r.in_capture);
  // Horizontal: F_p = (0 + 0 + 2)/4 = 0.5, reward 1/6.
  r = reward_terms(region, DurationReward::Faster, {0.0, 0.0, 0.0, 0.0}, 1, 200);
  EXPECT_DOUBLE_EQ(r.fp, 0.5);
  EXPECT_DOUBLE_EQ(r.reward, 0.5 / 3.0);
  // θ1 = π/4, θ2 = π/4: feet height (sin π/4 + sin π/2 + 2)/4.
  r = reward_terms(region, DurationReward::Faster, {kPi / 4, kPi / 4, 0.0, 0.0}, 1, 200);
  EXPECT_DOUBLE_EQ(r.fp, (std::sin(kPi / 4) + 1.0 + 2.0) / 4.0);
  // In the window but moving: |θ̇| = 1.0 and 0.5 → F_v = (4 − 1.5)/4 = 0.625, F_d = 0.
  r = reward_terms(region, DurationReward::Faster, {kPi / 2 + 0.1, -0.1, 1.0, -0.5}, 5, 200);
  EXPECT_DOUBLE_EQ(r.fp, 1.0);
  EXPECT_DOUBLE_EQ(r.fv, 0.625);
  EXPECT_DOUBLE_EQ(r.fd, 0.0);
  EXPECT_FALSE(r.in_capture);
  // Too fast: F_v = 0.
  r = reward_terms(region, DurationReward::Faster, {kPi / 2, 0.0, 2.5, 0.0}, 5, 200);
  EXPECT_DOUBLE_EQ(r.fv, 0.0);
}

TEST(AcrobotReward, VelocityRuleAnyVersusAll) {
  CaptureRegion region = kRegion;
  const State s{kPi / 2, 0.0, 0.1, 1.0};
  auto r = reward_terms(region, DurationReward::Faster, s, 20, 200);
  EXPECT_DOUBLE_EQ(r.fv, 1.0);  // Eq. 3 as printed: one small velocity suffices
  EXPECT_TRUE(r.in_capture);
  region.velocity_rule = VelocityRule::All;
  r = reward_terms(region, DurationReward::Faster, s, 20, 200);
  EXPECT_DOUBLE_EQ(r.fv, (4.0 - 1.1) / 4.0);
  EXPECT_FALSE(r.in_capture);
}

TEST(CaptureRegion, PositionWindowAcrossTheWrap) {
  const CaptureRegion region = kRegion;
  EXPECT_TRUE(region.in_position({kPi / 2 + 0.29, -0.29, 0, 0}));
  EXPECT_FALSE(region.in_position({kPi / 2 + 0.31, -0.31, 0, 0}));  // θ1 out
  EXPECT_FALSE(region.in_position({kPi / 2, 0.31, 0, 0}));          // θ1 + θ2 out
  // θ1 + θ2 = π/2 − 0.2 + 2π: the same direction as π/2 − 0.2 once wrapped.
  EXPECT_TRUE(region.in_position({kPi / 2 + 0.2, 2 * kPi - 0.4, 0, 0}));
  // θ1 given as π/2 + 2π and as π/2 − 2π.
  EXPECT_TRUE(region.in_position({kPi / 2 + 2 * kPi, 0.0, 0, 0}));
  EXPECT_TRUE(region.in_position({kPi / 2 - 2 * kPi, 0.1, 0, 0}));
  // θ2 = −π…π wrap: θ2 = 2π − 0.1 ≡ −0.1.
  EXPECT_TRUE(region.in_position({kPi / 2, 2 * kPi - 0.1, 0, 0}));
  EXPECT_FALSE(region.in_position({kHanging, 0.0, 0, 0}));
  EXPECT_NEAR(angular_distance(0.1, 2 * kPi - 0.1), 0.2, 1e-12);
}

TEST(AcrobotTask, EpisodeEndsInTheCaptureRegionOrAtDmax) {
  const auto task = make_task("acrobot_handstand");
  const std::vector<Point> starts{{{kPi / 2}}, {{kHanging}}};
  auto batch = task.start(starts);
  const ActionBatch noop = actions_of({1, 1});
  int decisions = 0;
  while (batch->any_active()) {
    batch->step(noop);
    ++decisions;
  }
  EXPECT_EQ(decisions, 200);
  const Outcome up = batch->outcome(0);
  EXPECT_TRUE(up.solved);
  EXPECT_EQ(up.steps, 1);
  EXPECT_DOUBLE_EQ(up.fitness, (1.0 + 1.0 + 199.0 / 200.0) / 3.0);
  const Outcome down = batch->outcome(1);
  EXPECT_FALSE(down.solved);
  EXPECT_EQ(down.steps, 200);
  EXPECT_NEAR(down.fitness, 0.0, 1e-12);
}

TEST(AcrobotTask, ObservationsAreWrapped) {
  const auto task = make_task("acrobot_handstand");
  const std::vector<Point> starts{{{kPi / 2 + 2 * kPi + 0.5, 2 * kPi - 0.1, 0.3, -0.2}}};
  auto batch = task.start(starts);
  EXPECT_NEAR(batch->observations()(0, 0), kPi / 2 + 0.5, 1e-12);
  EXPECT_NEAR(batch->observations()(0, 1), -0.1, 1e-12);
  EXPECT_DOUBLE_EQ(batch->observations()(0, 2), 0.3);
  const ActionBatch push = actions_of({2});
  for (int t = 0; t < 50 && batch->any_active(); ++t) {
    batch->step(push);
    EXPECT_GE(batch->observations()(0, 0), 0.0);
    EXPECT_LT(batch->observations()(0, 0), 2 * kPi);
    EXPECT_GE(batch->observations()(0, 1), -kPi);
    EXPECT_LT(batch->observations()(0, 1), kPi);
  }
}

TEST(AcrobotTask, EnergyObservationIsTheEnergyToGoOfEachLanesState) {
  // observe_energy: a fifth observation, E_upright − E(state): 2·g·(m1·lc1 + m2·(l1 + lc2)) = 39.2 J hanging at rest
  // (Table 1, lc = 0.5), 0 at rest upright; after every decision it is energy_to_go of the lane's state bit for bit,
  // and the states are those of the same episodes without it.
  const auto plain = make_task("acrobot_generalization");
  const auto task = make_task("acrobot_generalization", {{"observe_energy", {"true", "test"}}});
  EXPECT_EQ(plain.observation_size(), 4);
  ASSERT_EQ(task.observation_size(), 5);
  EXPECT_EQ(task.observation_names().back(), "energy_to_go");
  EXPECT_EQ(task.observation_bounds().high.size(), 5U);
  EXPECT_NEAR(task.observation_bounds().high[4], 39.2, 1e-9);
  Rng rng(5);
  std::vector<Point> starts{{{kHanging}}, {{kPi / 2}}};
  for (int k = 0; k < 9; ++k)
    starts.push_back({{rng.uniform(0, 2 * kPi), rng.uniform(-kPi, kPi), rng.normal(0, 2), rng.normal(0, 4)}});
  auto with = task.start(starts);
  auto without = plain.start(starts);
  EXPECT_NEAR(with->observations()(0, 4), 39.2, 1e-9);
  EXPECT_NEAR(with->observations()(1, 4), 0.0, 1e-9);
  ActionBatch step = actions_of(std::vector<int>(starts.size()));
  int compared = 0;
  while (with->any_active()) {
    for (auto& a : step.index) a = static_cast<int>(rng.below(3));
    with->step(step);
    without->step(step);
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(starts.size()); ++i) {
      if (with->active()[static_cast<std::size_t>(i)] == 0) continue;
      const auto& o = with->observations();
      const State s{o(i, 0), o(i, 1), o(i, 2), o(i, 3)};
      for (Eigen::Index j = 0; j < 4; ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(o(i, j)), std::bit_cast<std::uint64_t>(without->observations()(i, j)));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(o(i, 4)),
                std::bit_cast<std::uint64_t>(AcrobotTask::energy_to_go(task.settings().physics, s)));
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
  for (int i = 0; i < static_cast<int>(starts.size()); ++i) EXPECT_EQ(with->outcome(i), without->outcome(i));
}

TEST(AcrobotTask, BatchLanesMatchSingleEpisodes) {
  const auto task = make_task("acrobot_swingup");
  std::vector<Point> starts;
  starts.reserve(7);
  for (int k = 0; k < 7; ++k) starts.push_back({{0.9 * k}});
  auto batch = task.start(starts);
  ActionBatch actions = actions_of(std::vector<int>(starts.size()));
  int t = 0;
  while (batch->any_active()) {
    for (std::size_t i = 0; i < starts.size(); ++i) actions.index[i] = static_cast<int>((t / 3 + i) % 3);
    batch->step(actions);
    ++t;
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    auto single = task.start(std::span<const Point>(starts).subspan(i, 1));
    int u = 0;
    while (single->any_active()) {
      single->step(actions_of({static_cast<int>((u / 3 + i) % 3)}));
      ++u;
    }
    EXPECT_EQ(single->outcome(0), batch->outcome(static_cast<int>(i))) << "lane " << i;
  }
}

TEST(AcrobotTask, VectorLanesEqualTheScalarReferenceBitForBit) {
  // 13 and 45 lanes (a partial last vector register at any width) from random full states, random actions: after
  // every decision each lane's state and reward terms are the scalar decide() and reward_terms() bit for bit. In the
  // 45, every third lane starts at rest in the capture region and, without torque, ends after its first decision,
  // while the others end at 200 decisions or when captured: a third of every register's lanes end at once, and the
  // running lanes move to other slots (lane compaction).
  for (const int lanes : {13, 45}) {
    const auto task =
        make_task("acrobot_swingup", {{"velocity_rule", {"all", "test"}}, {"clip_velocity", {"true", "test"}}});
    const auto& st = task.settings();
    Rng rng(17);
    std::vector<Point> starts;
    for (int k = 0; k < lanes; ++k)
      if (lanes > 13 && k % 3 == 0)
        starts.push_back({{kPi / 2, 0.0, 0.0, 0.0}});
      else
        starts.push_back({{rng.uniform(0, 2 * kPi), rng.uniform(-kPi, kPi), rng.normal(0, 3), rng.normal(0, 6)}});
    auto batch = task.start(starts);
    std::vector<State> ref;
    ref.reserve(starts.size());
    for (const auto& p : starts)  // the task wraps a start's angles as it does after every decision
      ref.push_back({wrap_0_2pi(p.values[0]), wrap_pi(p.values[1]), p.values[2], p.values[3]});
    std::vector<int> steps(starts.size(), 0);
    std::vector<double> best(starts.size(), 0.0);
    ActionBatch step = actions_of(std::vector<int>(starts.size()));
    const std::vector<int>& actions = step.index;
    std::array<double, 10> info{};
    int compared = 0;
    while (batch->any_active()) {
      std::vector<std::uint8_t> was(batch->active().begin(), batch->active().end());
      for (auto& a : step.index) a = static_cast<int>(rng.below(3));
      if (lanes > 13)
        for (std::size_t k = 0; k < starts.size(); k += 3)
          step.index[k] = 1;  // no torque: the lane is captured at once
      batch->step(step);
      for (std::size_t i = 0; i < starts.size(); ++i) {
        if (was[i] == 0) continue;
        ref[i] = decide(st.physics, ref[i], static_cast<double>(actions[i] - 1));
        const auto r = reward_terms(st.region, st.duration, ref[i], ++steps[i], st.max_steps);
        batch->info(static_cast<int>(i), info);
        for (std::size_t j = 0; j < 4; ++j) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(info[j]), std::bit_cast<std::uint64_t>(ref[i][j])) << "lane " << i;
          ASSERT_EQ(std::bit_cast<std::uint64_t>(
                        batch->observations()(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j))),
                    std::bit_cast<std::uint64_t>(ref[i][j]))
              << "lane " << i;
        }
        ASSERT_EQ(std::bit_cast<std::uint64_t>(batch->last_reward(static_cast<int>(i))),
                  std::bit_cast<std::uint64_t>(r.reward));
        ASSERT_EQ(info[9] != 0.0, r.in_capture);
        best[i] = std::max(best[i], r.reward);  // G = max over the decisions (Eq. 5)
        const Outcome o = batch->outcome(static_cast<int>(i));
        ASSERT_EQ(std::bit_cast<std::uint64_t>(o.fitness), std::bit_cast<std::uint64_t>(best[i])) << "lane " << i;
        ASSERT_EQ(o.steps, steps[i]) << "lane " << i;
        ASSERT_EQ(o.solved, r.in_capture) << "lane " << i;
        ++compared;
      }
    }
    EXPECT_GT(compared, 13 * 50);
    if (lanes > 13) {
      for (int k = 0; k < lanes; k += 3) EXPECT_EQ(steps[static_cast<std::size_t>(k)], 1) << "lane " << k;
    }
  }
}

TEST(AcrobotPoints, InitialSampleFollowsPpfAndIsUniformOtherwise) {
  const auto task = make_task("acrobot_swingup");  // p_pf = 0.5
  Rng rng(11);
  constexpr int n = 20000;
  int at_start = 0;
  std::array<int, 10> bins{};
  for (int i = 0; i < n; ++i) {
    const Point p = task.initial_point(rng);
    ASSERT_EQ(p.values.size(), 1u);
    if (p.values[0] == kHanging) {
      ++at_start;
    } else {
      ASSERT_GE(p.values[0], 0.0);
      ASSERT_LT(p.values[0], 2 * kPi);
      ++bins[static_cast<std::size_t>(p.values[0] / (2 * kPi) * 10)];
    }
  }
  EXPECT_NEAR(static_cast<double>(at_start) / n, 0.5, 0.015);  // σ = 0.0035
  double chi2 = 0;
  const double expected = (n - at_start) / 10.0;
  for (int b : bins) chi2 += (b - expected) * (b - expected) / expected;
  EXPECT_LT(chi2, 27.9);  // 9 dof, 0.1 %

  const auto general = make_task("acrobot_generalization");  // p_pf = 0
  int general_at_start = 0;
  for (int i = 0; i < 2000; ++i) general_at_start += general.initial_point(rng).values[0] == kHanging ? 1 : 0;
  EXPECT_EQ(general_at_start, 0);
}

TEST(AcrobotPoints, OffspringAreTheStartOrAParentOffsetByFiveHundredths) {
  const auto task = make_task("acrobot_swingup");
  const std::vector<Point> parents{{{0.02}}, {{1.0}}, {{2.0}}, {{6.27}}};
  Rng rng(5);
  constexpr int n = 20000;
  int at_start = 0, plus = 0, minus = 0;
  for (int i = 0; i < n; ++i) {
    const double x = task.offspring_point(parents, rng).values.at(0);
    if (x == kHanging) {
      ++at_start;
      continue;
    }
    bool matched = false;
    for (const auto& p : parents) {
      const double d = wrap_pi(x - p.values[0]);
      if (std::abs(d - 0.05) < 1e-12) {
        ++plus;
        matched = true;
      } else if (std::abs(d + 0.05) < 1e-12) {
        ++minus;
        matched = true;
      }
    }
    ASSERT_TRUE(matched) << x;
    ASSERT_GE(x, 0.0);  // 0.02 − 0.05 wraps to 2π − 0.03
    ASSERT_LT(x, 2 * kPi);
  }
  EXPECT_NEAR(static_cast<double>(at_start) / n, 0.5, 0.015);
  EXPECT_NEAR(static_cast<double>(plus) / (plus + minus), 0.5, 0.02);
}

TEST(AcrobotPoints, PopulationReplacementKeepsSizeAndSurvivors) {
  const auto task = make_task("acrobot_swingup");
  Rng rng(3);
  PointPopulation pop(task, 120, rng);  // the task is its own start distribution
  const auto before = pop.points();
  std::vector<IdentifiedPoint> old(before.begin(), before.end());
  const auto added = pop.replace(task, 20, rng);
  EXPECT_EQ(added.size(), 20u);
  EXPECT_EQ(pop.size(), 120u);
  int survivors = 0;
  for (const auto& p : pop.points()) {
    for (const auto& o : old)
      if (o.id == p.id) {
        EXPECT_EQ(o.point, p.point);
        ++survivors;
      }
  }
  EXPECT_EQ(survivors, 100);
  for (const auto& a : added) EXPECT_GT(a.id, 120u);
}

TEST(AcrobotTestSet, TwoHundredEquallySpacedStartsNineteenTrivial) {
  const auto task = make_task("acrobot_generalization");
  const auto pts = task.test_points();
  ASSERT_EQ(pts.size(), 200u);
  int trivial = 0;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_DOUBLE_EQ(pts[k].values[0], static_cast<double>(k) * 2 * kPi / 200);
    if (task.is_trivial(pts[k])) {
      ++trivial;
      EXPECT_GE(k, 41u);
      EXPECT_LE(k, 59u);
    }
  }
  EXPECT_EQ(trivial, 19);
}

TEST(AcrobotSimulate, CsvMatchesTheDynamicsAndStopsAtTheEnd) {
  const std::string actions = "1\n1\n-1\n0\n1\n";
  const auto r = test::run_cli(
      {"simulate", "--task", "acrobot_swingup", "--start", "4.71238898038469", "--actions", "-"}, actions);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,theta1,theta2,dtheta1,dtheta2,action,Fp,Fv,Fd,G,in_capture_region");
  const Physics p = kPhysics;
  State s{4.71238898038469, 0, 0, 0};
  const std::array<double, 5> torques{1, 1, -1, 0, 1};
  int rows = 0;
  while (std::getline(in, line)) {
    s = decide(p, s, torques[static_cast<std::size_t>(rows)]);
    std::vector<double> v;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 11u);
    EXPECT_EQ(v[0], rows + 1);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(v[j + 1], s[j]);
    EXPECT_EQ(v[5], torques[static_cast<std::size_t>(rows)]);
    const auto terms = reward_terms(kRegion, DurationReward::Faster, s, rows + 1, 200);
    EXPECT_DOUBLE_EQ(v[6], terms.fp);
    ++rows;
  }
  EXPECT_EQ(rows, 5);

  // From upright at rest the episode ends after the first decision, however many actions follow.
  const auto up = test::run_cli(
      {"simulate", "--task", "acrobot_handstand", "--start", "1.5707963267948966", "--actions", "-"}, "0\n0\n0\n");
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_EQ(std::count(up.out.begin(), up.out.end(), '\n'), 2);
  EXPECT_NE(up.out.find(",1\n"), std::string::npos);  // in_capture_region = 1
}

TEST(AcrobotSimulate, BadActionsAndStartsAreUsageErrors) {
  const auto bad =
      test::run_cli({"simulate", "--task", "acrobot_swingup", "--start", "4.7", "--actions", "-"}, "1\n0\n2\n");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("<stdin>:3: '2' is not an action of this task (expected one of -1, 0, 1)"), std::string::npos)
      << bad.err;
  EXPECT_TRUE(bad.out.empty());
  const auto start = test::run_cli({"simulate", "--task", "acrobot_swingup", "--start", "up", "--actions", "-"}, "1\n");
  EXPECT_EQ(start.exit_code, 2);
  EXPECT_NE(start.err.find("'up' is not a number"), std::string::npos) << start.err;
  const auto missing = test::run_cli(
      {"simulate", "--task", "acrobot_swingup", "--start", "4.7", "--actions", "/nonexistent/actions.txt"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/actions.txt: cannot open action file"), std::string::npos) << missing.err;
}

TEST(AcrobotSimulate, StoredEightyDecisionSwingUpStillReachesTheCaptureRegion) {
  // A stored playthrough (OpenSpiel style): the action sequence of an SBB champion (seed 4 of the paper's swing-up
  // config) that reaches the capture region from the hanging start in 80 decisions, 2 fewer than Boone's A*.
  // Any change to the dynamics, integrator or capture region shows up here.
  const auto r = test::run_cli({"simulate", "--task", "acrobot_swingup", "--start", "4.71238898038469", "--actions",
                                test::source_path("tests/data/swingup_80_actions.txt").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line, last;
  int rows = -1, captured = 0;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
    captured += line.ends_with(",1") ? 1 : 0;
  }
  EXPECT_EQ(rows, 80);
  EXPECT_EQ(captured, 1);  // only the last decision is in the capture region
  EXPECT_EQ(last.rfind("80,", 0), 0u);
  EXPECT_TRUE(last.ends_with(",0.8666666666666667,1")) << last;  // G = (1 + 1 + 120/200) / 3
  // Under the stricter velocity reading (both velocities small) the same sequence does not end there.
  const auto strict =
      test::run_cli({"simulate", "--task", "acrobot_swingup", "--set", "velocity_rule=all", "--start",
                     "4.71238898038469", "--actions", test::source_path("tests/data/swingup_80_actions.txt").string()});
  ASSERT_EQ(strict.exit_code, 0) << strict.err;
  EXPECT_FALSE(strict.out.ends_with(",1\n"));
}
