// The NEAT algorithm (docs/design.md §6): exact population size, offspring allocation, speciation, evaluation counts,
// the XOR task, and a hand-built XOR network.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <set>

#include "double_pole/double_pole.hpp"
#include "neat/neat.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/random.hpp"
#include "neuroevo/registry.hpp"
#include "neuroevo/simd.hpp"
#include "support/registry.hpp"

using namespace neuroevo;
using namespace neuroevo::neat;

namespace {

using test::make_task;

Settings neat_settings(const GivenValues& given) {
  return settings().bind(settings().params().resolve(given, "neat"));
}

}  // namespace

TEST(Neat, PopulationSizeSpeciesAndCountsHoldEveryGeneration) {
  const auto task = make_task("acrobot_swingup", {{"max_steps", {"30", "t"}}});
  Evaluator ev(*task, 2);
  RunContext ctx{*task, ev, 21};
  Neat neat(neat_settings({{"point_population", {"20", "t"}},
                           {"point_gap", {"4", "t"}},
                           {"compatibility_threshold", {"1.0", "t"}}}));  // a low δ: many species
  neat.initialize(ctx);
  std::size_t most_species = 0;
  for (int g = 0; g < 12; ++g) {
    const auto before = ev.counts().evaluations;
    neat.run_generation(ctx, g);
    ASSERT_EQ(neat.organisms().size(), 150u);
    // every genome is new each generation: 150 × 20 outcomes
    ASSERT_EQ(ev.counts().evaluations - before, 150u * 20u);
    // every organism is within δ of its species' representative, and every species has members
    std::map<int, int> members;
    for (const auto& o : neat.organisms()) {
      ++members[o.species];
      const auto sp = std::find_if(neat.species().begin(), neat.species().end(),
                                   [&](const Species& s) { return s.id == o.species; });
      ASSERT_NE(sp, neat.species().end());
      ASSERT_LT(Genome::distance(o.genome(), sp->representative, settings().defaults().compatibility), 1.0);
    }
    ASSERT_EQ(members.size(), neat.species().size());
    most_species = std::max(most_species, neat.species().size());
    const auto offspring = allocate_offspring(neat.organisms(), neat.species(), 150, 15, false).offspring;
    ASSERT_EQ(std::accumulate(offspring.begin(), offspring.end(), 0), 150);
  }
  EXPECT_GT(most_species, 3u);
}

TEST(Neat, XorIsSolvedAndTheSolverIsTheChampion) {
  const auto task = make_task("xor");
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 3};
  Neat neat(neat_settings({{"point_population", {"1", "t"}},
                           {"point_gap", {"0", "t"}},
                           {"stop_when_solved", {"true", "t"}},
                           {"generations", {"100", "t"}}}));
  neat.initialize(ctx);
  int g = 0;
  while (!neat.finished_early() && g < 100) neat.run_generation(ctx, g++);
  ASSERT_TRUE(neat.finished_early()) << "XOR not solved in 100 generations";
  const std::vector<Point> one{Point{}};
  const Outcome o = run_episodes(*task, neat.champion(), one).front();
  EXPECT_TRUE(o.solved);
  EXPECT_GT(o.fitness, 9.0);  // all four on the right side of 0.5: Σ|error| < 2 → (4 − Σ)² > 4; typically far more
  EXPECT_GE(dynamic_cast<const NeatPolicy&>(neat.champion()).genome().hidden(), 1);  // XOR needs a hidden node
  EXPECT_EQ(ev.counts().evaluations, static_cast<std::uint64_t>(150 * g));
  ASSERT_TRUE(ev.counts().evaluations_to_solve.has_value());
  EXPECT_GT(*ev.counts().evaluations_to_solve, 150u * static_cast<std::uint64_t>(g - 1));
}

TEST(XorTask, AHandBuiltNetworkScoresByHand) {
  // h = σ(4·x1 + 4·x2 − 2) (an OR), out = σ(−4·x1 − 4·x2 + 8·h − 2): with the steepened σ a clean XOR.
  const Genome g = Genome::from_genes(
      {{1, NodeType::Input}, {2, NodeType::Input}, {3, NodeType::Bias}, {4, NodeType::Output}, {5, NodeType::Hidden}},
      {{1, 5, 4.0, true, false, 1},
       {2, 5, 4.0, true, false, 2},
       {3, 5, -2.0, true, false, 3},
       {1, 4, -4.0, true, false, 4},
       {2, 4, -4.0, true, false, 5},
       {5, 4, 8.0, true, false, 6},
       {3, 4, -2.0, true, false, 7}});
  const NeatPolicy policy(g);
  const auto task = make_task("xor");
  const std::vector<Point> one{Point{}};
  const Outcome o = run_episodes(*task, policy, one).front();
  EXPECT_TRUE(o.solved);
  EXPECT_EQ(o.steps, 40);
  // By hand, for the relaxed (feed-forward) network: out(x) = σ(−4x1 − 4x2 + 8·σ(4x1 + 4x2 − 2) − 2).
  auto out = [](double a, double b) {
    return steepened_sigmoid(-4 * a - 4 * b + 8 * steepened_sigmoid(4 * a + 4 * b - 2) - 2);
  };
  const double err = out(0, 0) + (1 - out(0, 1)) + (1 - out(1, 0)) + out(1, 1);
  EXPECT_NEAR(o.fitness, (4 - err) * (4 - err), 1e-9);
  // A policy of discrete actions cannot play a continuous task.
  const auto& sbb = test::registry().algorithm("sbb");
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 1};
  auto algorithm = sbb.create(sbb.schema.defaults());
  EXPECT_THROW(algorithm->initialize(ctx), UsageError);
}

TEST(DoublePole, PhysicsEquilibriumSymmetryAndFailure) {
  using namespace neuroevo::double_pole;
  const Physics p;
  // Upright at rest with no force (output 0.5) stays exactly there.
  const State rest{0, 0, 0, 0, 0, 0};
  EXPECT_EQ(decide(p, rest, 0.5), rest);
  // Mirror symmetry: the mirrored start with the mirrored force gives the mirrored trajectory.
  State a{0.1, 0.2, 0.05, -0.1, 0.02, 0.3}, b{-0.1, -0.2, -0.05, 0.1, -0.02, -0.3};
  for (int t = 0; t < 200; ++t) {
    const double out = 0.5 + 0.4 * std::sin(0.1 * t);
    a = decide(p, a, out);
    b = decide(p, b, 1.0 - out);
  }
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(a[j], -b[j], 1e-12);
  // Uncontrolled, the system started with the long pole at 4° fails within a second: the cart's reaction tips the
  // short pole past 36° first.
  State s{0, 0, 0.07, 0, 0, 0};
  int t = 0;
  while (!failed(s) && t < 1000) {
    s = decide(p, s, 0.5);
    ++t;
  }
  EXPECT_GT(t, 5);
  EXPECT_LT(t, 100);
  EXPECT_GT(std::max(std::abs(s[2]), std::abs(s[4])), 0.628329);
  EXPECT_LT(std::abs(s[0]), 2.4);
  // A push to the right accelerates the cart to the right and the poles back.
  const State d = derivatives(p, rest, 10.0);
  EXPECT_GT(d[1], 0.0);
  EXPECT_LT(d[3], 0.0);
  EXPECT_LT(d[5], 0.0);
}

namespace {

// The pole's physics as it was written before the lockstep kernel (NEAT 1.2.1's CartPole::step and our RK4, every
// constant product computed where it is used): the kernel must give these bits.
double_pole::State written_out_decide(const double_pole::Physics& p, const double_pole::State& s, double output) {
  using double_pole::State;
  auto derivatives = [&](const State& x, double force) -> State {
    const double c1 = std::cos(x[2]), s1 = std::sin(x[2]), c2 = std::cos(x[4]), s2 = std::sin(x[4]);
    const double gs1 = p.gravity * s1, gs2 = p.gravity * s2;
    const double ml1 = p.pole1_half_length * p.pole1_mass, ml2 = p.pole2_half_length * p.pole2_mass;
    const double t1 = p.pole_friction * x[3] / ml1, t2 = p.pole_friction * x[5] / ml2;
    const double f1 = ml1 * x[3] * x[3] * s1 + 0.75 * p.pole1_mass * c1 * (t1 + gs1);
    const double f2 = ml2 * x[5] * x[5] * s2 + 0.75 * p.pole2_mass * c2 * (t2 + gs2);
    const double m1 = p.pole1_mass * (1.0 - 0.75 * c1 * c1);
    const double m2 = p.pole2_mass * (1.0 - 0.75 * c2 * c2);
    const double xacc = (force + f1 + f2) / (m1 + m2 + p.cart_mass);
    const double a1 = -0.75 * (xacc * c1 + gs1 + t1) / p.pole1_half_length;
    const double a2 = -0.75 * (xacc * c2 + gs2 + t2) / p.pole2_half_length;
    return {x[1], xacc, x[3], a1, x[5], a2};
  };
  const double force = (output - 0.5) * p.force_magnitude * 2.0;
  State x = s;
  for (int i = 0; i < 2; ++i) {
    auto add = [](const State& a, const State& d, double k) {
      State r;
      for (std::size_t j = 0; j < 6; ++j) r[j] = a[j] + k * d[j];
      return r;
    };
    const double h = p.tau;
    const State k1 = derivatives(x, force);
    const State k2 = derivatives(add(x, k1, h / 2), force);
    const State k3 = derivatives(add(x, k2, h / 2), force);
    const State k4 = derivatives(add(x, k3, h), force);
    for (std::size_t j = 0; j < 6; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
  }
  return x;
}

}  // namespace

TEST(DoublePole, ScalarKernelEqualsTheWrittenOutEquationsBitForBit) {
  using namespace neuroevo::double_pole;
  const Physics p;
  Rng rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    State s{rng.uniform(-2, 2), rng.uniform(-2, 2),     rng.uniform(-0.6, 0.6),
            rng.uniform(-3, 3), rng.uniform(-0.6, 0.6), rng.uniform(-3, 3)};
    for (int t = 0; t < 20; ++t) {
      const double out = rng.uniform(0, 1);
      const State want = written_out_decide(p, s, out);
      s = decide(p, s, out);
      for (std::size_t j = 0; j < 6; ++j)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(s[j]), std::bit_cast<std::uint64_t>(want[j])) << trial << " " << t;
    }
  }
}

TEST(DoublePole, VectorLanesEqualTheScalarReferenceBitForBit) {
  // 21 lanes (full registers and a partial one at any width) from random states, random outputs (some outside
  // [0, 1], which the task clamps): after every decision each running lane's state is the scalar decide() bit for
  // bit. Lanes fail at different decisions, so the running ones are gathered from scattered positions, and the last
  // chunk of the running lanes takes each register the step picks by its size: the scalar kernel for 1, simd::Batch2
  // for 2, simd::Batch4 for 3 or 4, the widest for more.
  using namespace neuroevo::double_pole;
  for (const char* name : {"double_pole", "double_pole_nv"}) {
    const auto task = make_task(name, {{"max_steps", {"400", "t"}}});
    Rng rng(23);
    std::vector<Point> starts;
    starts.reserve(21);
    for (int k = 0; k < 21; ++k)
      starts.push_back({{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5),
                         rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5)}});
    auto batch = task->start(starts);
    std::vector<State> ref;
    ref.reserve(starts.size());
    for (const auto& q : starts)
      ref.push_back({q.values[0], q.values[1], q.values[2], q.values[3], q.values[4], q.values[5]});
    ActionBatch actions(task->action_space(), static_cast<int>(starts.size()));
    std::array<double, 6> info{};
    int compared = 0, decisions = 0;
    std::set<std::size_t> chunks;  // sizes of the last chunk of running lanes
    while (batch->any_active()) {
      std::vector<std::uint8_t> was(batch->active().begin(), batch->active().end());
      const auto running = static_cast<std::size_t>(std::count(was.begin(), was.end(), std::uint8_t{1}));
      chunks.insert(running % simd::kWidth == 0 ? simd::kWidth : running % simd::kWidth);
      for (std::size_t i = 0; i < starts.size(); ++i)
        actions.values(static_cast<Eigen::Index>(i), 0) = rng.uniform(-0.2, 1.2);
      batch->step(actions);
      ++decisions;
      for (std::size_t i = 0; i < starts.size(); ++i) {
        if (was[i] == 0) continue;
        ref[i] = decide(Physics{}, ref[i], std::clamp(actions.values(static_cast<Eigen::Index>(i), 0), 0.0, 1.0));
        batch->info(static_cast<int>(i), info);
        for (std::size_t j = 0; j < 6; ++j)
          ASSERT_EQ(std::bit_cast<std::uint64_t>(info[j]), std::bit_cast<std::uint64_t>(ref[i][j]))
              << name << " lane " << i << " decision " << decisions;
        EXPECT_EQ(batch->active()[i] == 0, failed(ref[i]) || decisions == 400) << name << " lane " << i;
        ++compared;
      }
    }
    EXPECT_GT(compared, 21 * 5) << name;
    EXPECT_GT(decisions, 10) << name;
    EXPECT_TRUE(chunks.count(1) && chunks.count(2) && (simd::kWidth <= 2 || chunks.count(3) || chunks.count(4)) &&
                (simd::kWidth <= 4 || chunks.count(5) || chunks.count(6) || chunks.count(7) || chunks.count(8)))
        << name << ": not every register width ran";
  }
}

TEST(DoublePole, PoliciesSharingOneLockstepBatchScoreAsAlone) {
  // One start per policy: the evaluator plays up to batch_width such pieces in one batch of the task, a controller
  // per policy. Each outcome must be the one the policy's own batch gives (batch width 1), on XOR and the pole.
  for (const char* name : {"double_pole", "xor"}) {
    const auto task = make_task(name, {});
    Rng rng(9);
    InnovationTracker tracker(100, 0);
    std::vector<NeatPolicy> policies;
    policies.reserve(40);
    for (int i = 0; i < 40; ++i) policies.emplace_back(Genome::minimal(task->observation_size(), 1, tracker, rng), 0.5);
    std::vector<const Policy*> refs;
    refs.reserve(policies.size());
    for (const auto& p : policies) refs.push_back(&p);
    const std::vector<Point> points{default_points(*task).front()};
    const Evaluator together(*task, 1, 64), alone(*task, 1, 1);
    const auto a = together.judge(refs, points), b = alone.judge(refs, points);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i].fitness), std::bit_cast<std::uint64_t>(b[i].fitness)) << name << i;
      EXPECT_EQ(a[i].steps, b[i].steps) << name << " " << i;
      EXPECT_EQ(a[i].solved, b[i].solved) << name << " " << i;
    }
  }
}

TEST(DoublePole, TaskScoresStepsBalanced) {
  const auto task = make_task("double_pole", {{"max_steps", {"500", "t"}}});
  // A constant push fails quickly; the outcome is the fraction of max_steps balanced.
  const Genome push = Genome::from_genes({{1, NodeType::Input},
                                          {2, NodeType::Input},
                                          {3, NodeType::Input},
                                          {4, NodeType::Input},
                                          {5, NodeType::Input},
                                          {6, NodeType::Input},
                                          {7, NodeType::Bias},
                                          {8, NodeType::Output}},
                                         {{7, 8, 2.0, true, false, 1}});
  const NeatPolicy policy(push);
  const std::vector<Point> start{*task->success_point()};
  const Outcome o = run_episodes(*task, policy, start).front();
  EXPECT_FALSE(o.solved);
  EXPECT_GT(o.steps, 1);
  EXPECT_LT(o.steps, 500);
  EXPECT_DOUBLE_EQ(o.fitness, o.steps / 500.0);
}
