// NEAT 1.2.1 behaviours: the network flushed between XOR's patterns, lanes leaving lockstep when they
// are flushed apart, the bias value reaching the network, the non-Markov double pole's damping fitness, test starts
// and goal, new nodes numbered after the starter's, and add-link weights shared within a generation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "double_pole/double_pole.hpp"
#include "neat/neat.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/random.hpp"
#include "neuroevo/trajectory.hpp"
#include "support/registry.hpp"

using namespace neuroevo;
using namespace neuroevo::neat;

namespace {

using test::make_task;

// x1, x2, bias, out: out = σ(w1·x1 + w2·x2 + wb + ws·out_prev), a self-loop that carries state between decisions.
Genome looped_output(double w1, double w2, double wb, double ws) {
  return Genome::from_genes(
      {{1, NodeType::Input}, {2, NodeType::Input}, {3, NodeType::Bias}, {4, NodeType::Output}},
      {{1, 4, w1, true, false, 1}, {2, 4, w2, true, false, 2}, {3, 4, wb, true, false, 3}, {4, 4, ws, true, true, 4}});
}

// The output after `hold` decisions on input x, from `state`.
double held(const Network& net, Network::State& state, std::array<double, 2> x, int hold) {
  std::array<double, 1> out{};
  for (int t = 0; t < hold; ++t) net.activate(state, x, out);
  return out[0];
}

double xor_fitness(const std::array<double, 4>& out) {
  const double err = out[0] + (1 - out[1]) + (1 - out[2]) + out[3];
  return (4 - err) * (4 - err);
}

constexpr std::array<std::array<double, 2>, 4> kPatterns{{{0, 0}, {0, 1}, {1, 0}, {1, 1}}};

}  // namespace

TEST(XorTask, AFlushedNetworkAnswersEachPatternIndependentlyOfTheOrder) {
  const Genome g = looped_output(1.5, 1.0, -0.7, -2.0);
  const NeatPolicy policy(g);
  const Network& net = policy.network();
  constexpr int kHold = 4;
  // Each pattern's answer from a fresh network, and the same pattern after another one has run first: equal.
  std::array<double, 4> fresh{};
  for (std::size_t p = 0; p < 4; ++p) {
    auto s = net.new_state();
    fresh[p] = held(net, s, kPatterns[p], kHold);
    auto after = net.new_state();
    held(net, after, kPatterns[3 - p], kHold);
    net.reset(after);
    EXPECT_EQ(held(net, after, kPatterns[p], kHold), fresh[p]) << "pattern " << p;
  }
  // Without a flush, the state runs on: pattern p starts from where pattern p − 1 left the self-loop.
  std::array<double, 4> carried{};
  auto s = net.new_state();
  for (std::size_t p = 0; p < 4; ++p) carried[p] = held(net, s, kPatterns[p], kHold);
  ASSERT_NE(carried[1], fresh[1]);

  const std::vector<Point> one{Point{}};
  const auto flushed = make_task("xor", {{"hold", {std::to_string(kHold), "t"}}});
  const auto running = make_task("xor", {{"hold", {std::to_string(kHold), "t"}}, {"flush", {"false", "t"}}});
  EXPECT_DOUBLE_EQ(run_episodes(*flushed, policy, one).front().fitness, xor_fitness(fresh));
  EXPECT_DOUBLE_EQ(run_episodes(*running, policy, one).front().fitness, xor_fitness(carried));
}

TEST(NeatPolicy, LanesFlushedApartLeaveLockstepAndMatchTheScalarNetwork) {
  // A grown genome with recurrent links; 6 lanes over 30 decisions, some lanes flushed at decision 7, all at 15,
  // others at 22: every lane's action equals the scalar network run on that lane with the same flushes.
  Rng rng(5);
  InnovationTracker tracker(7, 1);  // new nodes after the starter's 3 inputs, bias and 2 outputs
  const MutationSettings ms{2.5, 0.5, 20};
  Genome genome = Genome::minimal(3, 2, tracker, rng);
  for (int m = 0; m < 30; ++m) {
    if (rng.bernoulli(0.4)) genome.mutate_add_node(tracker, rng);
    if (rng.bernoulli(0.6)) genome.mutate_add_link(ms, tracker, rng);
    genome.mutate_weights(ms, rng);
  }
  ASSERT_TRUE(std::any_of(genome.connections().begin(), genome.connections().end(),
                          [](const ConnectionGene& c) { return c.recurrent && c.enabled; }));
  const NeatPolicy policy(genome);
  constexpr int kLanes = 6;
  auto controller = policy.controller(kLanes);
  std::vector<Network::State> single(kLanes, policy.network().new_state());
  const ActionSpace space = ActionSpace::box({0.0, 0.0}, {1.0, 1.0});
  ActionBatch actions(space, kLanes);
  Observations obs(kLanes, 3);
  const std::vector<std::uint8_t> active(kLanes, 1);
  for (int t = 0; t < 30; ++t) {
    std::vector<std::uint8_t> flush(kLanes, 0);
    if (t == 7) flush = {1, 0, 0, 1, 1, 0};
    if (t == 15) flush.assign(kLanes, 1);
    if (t == 22) flush = {0, 1, 0, 0, 0, 0};
    controller->flush(flush);
    for (int lane = 0; lane < kLanes; ++lane) {
      if (flush[static_cast<std::size_t>(lane)] != 0) policy.network().reset(single[static_cast<std::size_t>(lane)]);
      for (int j = 0; j < 3; ++j) obs(lane, j) = rng.normal(0.0, 1.5);
    }
    controller->act(obs, active, actions);
    for (int lane = 0; lane < kLanes; ++lane) {
      const std::array<double, 3> x{obs(lane, 0), obs(lane, 1), obs(lane, 2)};
      std::array<double, 2> y{};
      policy.network().activate(single[static_cast<std::size_t>(lane)], x, y);
      for (int k = 0; k < 2; ++k)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(actions.values(lane, k)), std::bit_cast<std::uint64_t>(y[k]))
            << "decision " << t << " lane " << lane << " output " << k;
    }
  }
}

TEST(NeatNetwork, TheBiasValueReachesTheNetworkAndTheChampionFile) {
  // out = σ(2 · bias): the bias node holds the configured value.
  const Genome g = Genome::from_genes({{1, NodeType::Input}, {2, NodeType::Bias}, {3, NodeType::Output}},
                                      {{2, 3, 2.0, true, false, 1}});
  std::array<double, 1> out{};
  const std::array<double, 1> x{0.0};
  for (const double bias : {1.0, 0.5}) {
    const NeatPolicy policy(g, bias);
    auto s = policy.network().new_state();
    policy.network().activate(s, x, out);
    EXPECT_DOUBLE_EQ(out[0], steepened_sigmoid(2.0 * bias));
    const nlohmann::json j = policy.to_json();
    EXPECT_EQ(j.contains("bias"), bias != 1.0);  // a first-edition champion file (no bias) reads as 1
    EXPECT_EQ(NeatPolicy::load(j).bias(), bias);
  }
  // The algorithm's `bias` setting reaches every genome it makes.
  const auto task = make_task("double_pole", {{"max_steps", {"50", "t"}}});
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 3};
  Neat algorithm(settings().bind(settings().params().resolve({{"population", {"12", "t"}},
                                                              {"point_population", {"1", "t"}},
                                                              {"point_gap", {"0", "t"}},
                                                              {"bias", {"0.5", "t"}}},
                                                             "neat")));
  algorithm.initialize(ctx);
  for (int generation = 0; generation < 3; ++generation) algorithm.run_generation(ctx, generation);
  for (const auto& o : algorithm.organisms()) EXPECT_EQ(o.policy->bias(), 0.5);
}

TEST(DoublePoleNv, DampingFitnessOfATraceComputedByHand) {
  using namespace neuroevo::double_pole;
  const Physics p;
  const auto task = make_task("double_pole_nv");
  ASSERT_EQ(task->observation_size(), 3);
  // A linear controller of the full state (read from the trace's info columns, so the observations do not limit it),
  // and a constant push: the first balances for more than 100 decisions and then fails, the second fails at once.
  const std::array<double, 6> gains{0.24, -0.57, -1.1, -2.19, 2.29, 0.64};
  for (const bool steer : {true, false}) {
    SCOPED_TRACE(steer ? "linear controller" : "no force");
    // By hand, as NEAT 1.2.1's CartPole::evalNet: jiggle of each balanced decision's state, the sum over the last 100.
    State s{0, 0, 0.07, 0, 0, 0};
    std::vector<double> jiggle;
    auto action = [&](const State& x) {
      if (!steer) return 0.5;
      double o = 0.5;
      for (std::size_t j = 0; j < 6; ++j) o += gains[j] * x[j];
      return std::clamp(o, 0.0, 1.0);
    };
    while (jiggle.size() < 1000) {
      s = decide(p, s, action(s));
      if (failed(s)) break;
      jiggle.push_back(std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2]) + std::abs(s[3]));
    }
    const auto balanced = static_cast<int>(jiggle.size());
    double expected = 0.1 * balanced / 1000.0;
    if (balanced > 100) {
      double j = 0.0;
      for (std::size_t k = jiggle.size() - 100; k < jiggle.size(); ++k) j += jiggle[k];
      expected += 0.9 * 0.75 / j;
    }
    if (steer) {
      EXPECT_GT(balanced, 100);
      EXPECT_LT(balanced, 1000);
    } else {
      EXPECT_LT(balanced, 100);
    }
    Outcome outcome;
    State now{};
    trajectory(
        *task, Point{{0, 0, 0.07, 0, 0, 0}},
        [&](const EpisodeBatch& batch, ActionBatch& a) {
          batch.info(0, now);  // the state the next decision sees
          a.values(0, 0) = action(now);
          return true;
        },
        &outcome);
    EXPECT_EQ(outcome.steps, std::max(balanced, 1));
    EXPECT_DOUBLE_EQ(outcome.fitness, expected);
    EXPECT_FALSE(outcome.solved);
  }
}

TEST(DoublePoleNv, TestStartsAndAGoalThatAFailingPolicyMisses) {
  const auto task = make_task("double_pole_nv");
  ASSERT_NE(task->starts(), nullptr);
  const auto tests = task->starts()->test_points();
  ASSERT_EQ(tests.size(), 625u);
  // The corners of NEAT 1.2.1's grid: 0.05 and 0.95 of ±2.16 m, ±1.35 m/s, ±3.6°, ±8.6°/s; the short pole at rest.
  EXPECT_NEAR(tests.front().values[0], -1.944, 1e-12);
  EXPECT_NEAR(tests.back().values[0], 1.944, 1e-12);
  EXPECT_NEAR(tests.back().values[1], 1.215, 1e-12);
  EXPECT_NEAR(tests.back().values[2], 0.9 * 0.06283152, 1e-12);
  EXPECT_NEAR(tests.back().values[3], 0.9 * 0.15009752, 1e-12);
  for (const auto& t : tests) {
    EXPECT_EQ(t.values[4], 0.0);
    EXPECT_EQ(t.values[5], 0.0);
  }
  EXPECT_TRUE(task->has_goal());
  EXPECT_FALSE(task->success_point().has_value());
  // A network that never pushes (output σ(0) = 0.5) lets the poles fall, except from the five test starts at rest and
  // upright (ẋ = θ1 = θ̇1 = 0, x anywhere), an equilibrium it never leaves: the goal is missed.
  const Genome idle = Genome::from_genes(
      {{1, NodeType::Input}, {2, NodeType::Input}, {3, NodeType::Input}, {4, NodeType::Bias}, {5, NodeType::Output}},
      {{4, 5, 0.0, true, false, 1}});
  const NeatPolicy policy(idle, 0.5);
  EXPECT_FALSE(task->solves(policy));
  const TaskReport report = task->report(policy);
  EXPECT_EQ(report.metrics.at("generalization"), 5);
  EXPECT_EQ(report.metrics.at("long_test_passed"), false);
  // With no test starts required and a long test as short as a training episode, the goal is the long test alone.
  const auto easy = make_task("double_pole_nv", {{"long_steps", {"5", "t"}}, {"generalization_required", {"0", "t"}}});
  EXPECT_TRUE(easy->solves(policy));  // the poles take more than 5 decisions to fall
}

TEST(DoublePoleNv, TrainingSpreadDrawsStartsInsideTheScaledTestBox) {
  Rng rng(5);
  // Spread 0 (the default, NEAT 1.2.1): the standard start, the long pole at 0.07 rad, whatever the generator.
  const auto standard = make_task("double_pole_nv");
  const Point p0 = standard->starts()->initial_point(rng);
  EXPECT_EQ(p0.values, (std::vector<double>{0.0, 0.0, 0.07, 0.0, 0.0, 0.0}));
  const auto spread = make_task("double_pole_nv", {{"training_spread", {"0.5", "t"}}});
  const std::array<double, 4> half{2.16, 1.35, 0.06283152, 0.15009752};
  std::array<double, 4> lo{}, hi{};
  for (int k = 0; k < 2000; ++k) {
    const Point p = k % 2 == 0 ? spread->starts()->initial_point(rng) : spread->starts()->offspring_point({}, rng);
    ASSERT_EQ(p.values.size(), 6u);
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_LE(std::abs(p.values[j]), 0.5 * half[j]);
      lo[j] = std::min(lo[j], p.values[j]);
      hi[j] = std::max(hi[j], p.values[j]);
    }
    EXPECT_EQ(p.values[4], 0.0);
    EXPECT_EQ(p.values[5], 0.0);
  }
  // 2 000 uniform draws reach within 1 % of both ends of each range.
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_LT(lo[j], -0.49 * half[j]);
    EXPECT_GT(hi[j], 0.49 * half[j]);
  }
}

TEST(Neat, FreshPointsDrawEveryPointAnewEachGeneration) {
  const auto task = make_task("double_pole_nv", {{"training_spread", {"1", "t"}}, {"max_steps", {"200", "t"}}});
  auto make = [](bool fresh, int gap) {
    return settings().bind(settings().params().resolve({{"population", {"20", "t"}},
                                                        {"point_population", {"3", "t"}},
                                                        {"point_gap", {std::to_string(gap), "t"}},
                                                        {"fresh_points", {fresh ? "true" : "false", "t"}}},
                                                       "neat"));
  };
  EXPECT_THROW(make(true, 1), UsageError);
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 3};
  Neat algorithm(make(true, 0));
  algorithm.initialize(ctx);
  std::vector<nlohmann::json> seen;
  for (int g = 0; g < 3; ++g) {
    algorithm.run_generation(ctx, g);
    seen.push_back(algorithm.save_state().at("points"));
  }
  // Generation g evaluates points 3g + 1 … 3g + 3, each a new draw.
  for (std::size_t g = 0; g < seen.size(); ++g) {
    const auto& pts = seen[g].at("points");
    ASSERT_EQ(pts.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(pts[k].at("id").get<int>(), static_cast<int>(3 * g + k + 1));
    if (g == 0) continue;
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NE(pts[k].at("values"), seen[g - 1].at("points")[k].at("values"));
  }
  // A task without start points has nothing to draw anew: refused before the first generation.
  const auto xor_task = make_task("xor");
  Evaluator xor_ev(*xor_task, 1);
  RunContext xor_ctx{*xor_task, xor_ev, 3};
  Neat no_starts(settings().bind(settings().params().resolve(
      {{"point_population", {"1", "t"}}, {"point_gap", {"0", "t"}}, {"fresh_points", {"true", "t"}}}, "neat")));
  EXPECT_THROW(no_starts.initialize(xor_ctx), UsageError);
  // Without the switch and with point_gap 0 the points stay those of generation 0.
  Neat fixed(make(false, 0));
  fixed.initialize(ctx);
  fixed.run_generation(ctx, 0);
  const auto first = fixed.save_state().at("points");
  fixed.run_generation(ctx, 1);
  EXPECT_EQ(fixed.save_state().at("points"), first);
}

TEST(Neat, TheFirstSplitsOfARunAddNodes) {
  // New nodes are numbered after the starter's own (numbered from 1 they would collide with them, and a split would
  // only disable a link). With every offspring splitting a gene (p_add_node 1), each genome of generation 1 has
  // exactly one hidden node per disabled gene (toggle and re-enable off; its parents had neither).
  const auto task = make_task("xor");
  Evaluator ev(*task, 1);
  RunContext ctx{*task, ev, 11};
  Neat algorithm(settings().bind(settings().params().resolve({{"population", {"40", "t"}},
                                                              {"point_population", {"1", "t"}},
                                                              {"point_gap", {"0", "t"}},
                                                              {"p_add_node", {"1", "t"}},
                                                              {"p_toggle", {"0", "t"}},
                                                              {"p_reenable", {"0", "t"}}},
                                                             "neat")));
  algorithm.initialize(ctx);
  algorithm.run_generation(ctx, 0);
  algorithm.run_generation(ctx, 1);
  int split = 0;
  for (const auto& o : algorithm.organisms()) {
    const auto& genes = o.genome().connections();
    const auto disabled = std::count_if(genes.begin(), genes.end(), [](const ConnectionGene& c) { return !c.enabled; });
    EXPECT_EQ(disabled, o.genome().hidden());
    for (const auto& n : o.genome().nodes())
      if (n.type == NodeType::Hidden) {
        EXPECT_GT(n.id, 4);  // after x1, x2, bias and the output
      }
    split += o.genome().hidden();
  }
  EXPECT_GT(split, 20);  // most offspring were mutated (the rest are copies or mate-only)
}

TEST(NeatGenome, AddLinkReusesTheWeightOfTheGenerationsFirstSameLink) {
  // NEAT 1.2.1 keeps a new link's weight in its innovation record: the same link made again in the same generation
  // gets the same innovation and the same weight; in the next generation it is new again.
  InnovationTracker t(10, 20);
  const auto [i1, w1] = t.new_link(1, 5, false, 0.3);
  const auto [i2, w2] = t.new_link(1, 5, false, -0.9);
  EXPECT_EQ(i1, i2);
  EXPECT_EQ(w1, 0.3);
  EXPECT_EQ(w2, 0.3);
  const auto [i3, w3] = t.new_link(2, 5, false, -0.9);
  EXPECT_NE(i3, i1);
  EXPECT_EQ(w3, -0.9);
  const InnovationTracker copy = InnovationTracker::from_json(t.to_json());  // a checkpoint keeps the weights
  InnovationTracker resumed = copy;
  EXPECT_EQ(resumed.new_link(1, 5, false, 0.5).second, 0.3);
  t.new_generation();
  EXPECT_EQ(t.new_link(1, 5, false, 0.5).second, 0.5);
}
