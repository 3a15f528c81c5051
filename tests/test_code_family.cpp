// The SBB code family's mechanisms (docs/decisions.md, "the SBB code family"), each behind a switch that is off by
// default: the point rules (fresh draws, SCM's point key for parents and removal), a point population per level,
// unique bids, pruning, the frozen champion; and the training points' spread columns every task with starts logs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <set>

#include "acrobot/acrobot_task.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/study.hpp"
#include "neuroevo/point_population.hpp"
#include "sbb/sbb.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace neuroevo;
using namespace neuroevo::sbb;

namespace {

// Starts on a line: initial points at 100 + u (u uniform in [0, 1)), an offspring 0.25 beyond a uniformly chosen
// survivor, distances |a − b|. A point's value tells where it came from.
class LineStarts final : public Starts {
 public:
  Point initial_point(Rng& rng) const override { return Point{{100.0 + rng.uniform()}}; }
  Point offspring_point(std::span<const Point> survivors, Rng& rng) const override {
    return Point{{survivors[rng.below(survivors.size())].values[0] + 0.25}};
  }
};

PointPopulation line_population(std::vector<double> values) {
  nlohmann::json pts = nlohmann::json::array();
  for (std::size_t i = 0; i < values.size(); ++i) pts.push_back({{"id", i + 1}, {"values", {values[i]}}});
  struct NoTask final : Task {
    LineStarts line;
    int observation_size() const override { return 1; }
    ActionSpace action_space() const override { return ActionSpace::discrete({0, 1}); }
    int max_steps() const override { return 1; }
    std::unique_ptr<EpisodeBatch> start(std::span<const Point>) const override { return nullptr; }
    const Starts* starts() const override { return &line; }
  } task;
  return PointPopulation::from_json({{"next_id", values.size() + 1}, {"points", pts}}, task);
}

OutcomeTable table_of(std::size_t candidates, std::size_t points, const std::vector<double>& by_row) {
  OutcomeTable t{candidates, points, {}};
  for (const double g : by_row) t.outcomes.push_back({g, false, 1});
  return t;
}

Params sbb_params(const GivenValues& given, int levels = 1) {
  return settings(levels).params().resolve(given, levels == 1 ? "sbb" : "hsbb");
}

GivenValues small(const GivenValues& extra = {}) {
  GivenValues g{{"host_population", {"20", "t"}},
                {"host_gap", {"10", "t"}},
                {"point_population", {"16", "t"}},
                {"point_gap", {"4", "t"}}};
  for (const auto& e : extra) g[e.first] = e.second;
  return g;
}

std::unique_ptr<Task> generalization(int max_steps) {
  return test::make_task("acrobot_generalization", {{"max_steps", {std::to_string(max_steps), "test"}}});
}

// The root member that wins each decision of `host` from `points` (ties to the first), replayed here with the
// programs alone: the members that ever win.
std::set<std::size_t> winners(const Task& task, const PolicyTree& host, std::span<const Point> points) {
  std::set<std::size_t> won;
  auto batch = task.start(points);
  const ActionSpace space = task.action_space();
  while (batch->any_active()) {
    const Observations& obs = batch->observations();
    std::vector<int> actions(static_cast<std::size_t>(batch->lanes()), 0);
    for (int lane = 0; lane < batch->lanes(); ++lane) {
      if (batch->active()[static_cast<std::size_t>(lane)] == 0) continue;
      std::vector<double> o(static_cast<std::size_t>(obs.cols()));
      for (Eigen::Index c = 0; c < obs.cols(); ++c) o[static_cast<std::size_t>(c)] = obs(lane, c);
      std::size_t best = 0;
      double best_bid = 0.0;
      for (std::size_t m = 0; m < host.root().members.size(); ++m) {
        const double bid = lgp::execute(host.root().members[m].program, o);
        if (m == 0 || bid > best_bid) {
          best = m;
          best_bid = bid;
        }
      }
      won.insert(best);
      actions[static_cast<std::size_t>(lane)] = host.root().members[best].action;
    }
    batch->step(test::discrete_actions(space, actions));
  }
  return won;
}

}  // namespace

TEST(PointRules, KeyIsScmsShareTimesNearestNeighbourTerm) {
  // Points at 0, 1, 2, 10 (K = 1 + 4/10 = 1 nearest neighbour, largest distance 10); three candidates:
  //   point 0: outcomes 1, 0, 0   one above the mean: share (1 + 3 − 1)/3 = 1;  nearest 1: (1/10)²  squared: 1e-4
  //   point 1: outcomes 1, 1, 1   all above 0.999999 × mean: share 1/3;          nearest 1: 1e-4
  //   point 2: outcomes 0, 0, 0   mean 0: share 0
  //   point 3: outcomes .5, 0, 0  share 1;                                        nearest 8: (0.8²)² = 0.4096
  PointPopulation pop = line_population({0.0, 1.0, 2.0, 10.0});
  LineStarts line;
  pop.score(table_of(3, 4, {1, 1, 0, .5, 0, 1, 0, 0, 0, 1, 0, 0}), line);
  ASSERT_EQ(pop.keys().size(), 4u);
  EXPECT_NEAR(pop.keys()[0], 1e-4, 1e-15);
  EXPECT_NEAR(pop.keys()[1], 1e-4 / 3.0, 1e-15);
  EXPECT_EQ(pop.keys()[2], 0.0);
  EXPECT_NEAR(pop.keys()[3], 0.4096, 1e-12);
  // Removal by key takes the two lowest keys (points 2 and 1); the roulette breeds from point 3 about 4096 times
  // as often as from point 0.
  Rng rng(5);
  const auto added = pop.replace(line, 2, rng, {0.0, PointRules::Pick::Key, PointRules::Pick::Key});
  ASSERT_EQ(pop.size(), 4u);
  EXPECT_EQ(pop.points()[0].point.values[0], 0.0);
  EXPECT_EQ(pop.points()[1].point.values[0], 10.0);
  for (const auto& p : added) EXPECT_EQ(p.point.values[0], 10.25);
  EXPECT_TRUE(pop.keys().empty()) << "keys belong to the points they were computed for";
}

TEST(PointRules, RouletteFollowsTheKeysAndFallsBackToUniform) {
  LineStarts line;
  int from_a = 0, from_b = 0;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    // Points 0 and 1 are each other's nearest neighbour (distance 1 of largest 5): the same distance term; point 0's
    // outcomes (1, 0) have one candidate above the mean (share 1), point 1's (1, 1) both (share 1/2), point 2's
    // (0, 0) none (key 0: it goes). Keys 2 : 1.
    PointPopulation pop = line_population({0.0, 1.0, 5.0});
    Rng rng(static_cast<std::uint64_t>(t));
    pop.score(table_of(2, 3, {1, 1, 0, 0, 1, 0}), line);
    if (t == 0) {
      EXPECT_NEAR(pop.keys()[0], std::pow(0.2, 4), 1e-15);
      EXPECT_NEAR(pop.keys()[1], std::pow(0.2, 4) / 2, 1e-15);
      EXPECT_EQ(pop.keys()[2], 0.0);
    }
    const auto added = pop.replace(line, 1, rng, {0.0, PointRules::Pick::Key, PointRules::Pick::Key});
    (added[0].point.values[0] == 0.25 ? from_a : from_b) += 1;
  }
  // from_a ~ Binomial(4000, 2/3): mean 2667, s.d. 29.8
  EXPECT_NEAR(from_a, trials * 2.0 / 3.0, 5 * 29.8);
  EXPECT_EQ(from_a + from_b, trials);
  // All keys zero: an even wheel (SCM), the uniform removal is not used either way for the parent.
  int low = 0;
  for (int t = 0; t < trials; ++t) {
    PointPopulation pop = line_population({0.0, 1.0, 5.0});
    Rng rng(static_cast<std::uint64_t>(t) + 100000);
    pop.score(table_of(2, 3, {0, 0, 0, 0, 0, 0}), line);
    const auto added = pop.replace(line, 1, rng, {0.0, PointRules::Pick::Key, PointRules::Pick::Uniform});
    const double v = added[0].point.values[0];
    ASSERT_TRUE(v == 0.25 || v == 1.25 || v == 5.25) << v;
    low += v == 0.25 ? 1 : 0;
  }
  // uniform removal of one of three, then an even wheel over two: P(parent 0) = 2/3 × 1/2 = 1/3
  EXPECT_NEAR(low, trials / 3.0, 5 * std::sqrt(trials * (1.0 / 3) * (2.0 / 3)));
}

TEST(PointRules, FreshDrawsComeFromTheInitialRoutineAtTheirRate) {
  LineStarts line;
  int fresh = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    PointPopulation pop = line_population({0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
    Rng rng(static_cast<std::uint64_t>(t));
    for (const auto& p : pop.replace(line, 5, rng, {0.1, PointRules::Pick::Uniform, PointRules::Pick::Uniform}))
      fresh += p.point.values[0] >= 100.0 ? 1 : 0;
  }
  // Binomial(2000, 0.1): mean 200, s.d. 13.4
  EXPECT_NEAR(fresh, 200, 5 * 13.4);
  PointPopulation pop = line_population({0, 1, 2});
  Rng rng(1);
  for (const auto& p : pop.replace(line, 2, rng, {1.0, PointRules::Pick::Uniform, PointRules::Pick::Uniform}))
    EXPECT_GE(p.point.values[0], 100.0);
}

TEST(PointRules, KeysGoIntoTheCheckpointOnlyWhenScored) {
  LineStarts line;
  PointPopulation pop = line_population({0.0, 1.0, 2.0});
  EXPECT_FALSE(pop.to_json().contains("keys"));  // a default run's checkpoint is unchanged
  pop.score(table_of(1, 3, {1, 0, 0.5}), line);
  const auto j = pop.to_json();
  ASSERT_TRUE(j.contains("keys"));
  const auto task = generalization(5);
  auto bad = j;
  bad["keys"] = {0.1, 0.2};
  EXPECT_THROW(PointPopulation::from_json(bad, *task), UsageError);
  bad["keys"] = {0.1, -0.2, 0.0};
  EXPECT_THROW(PointPopulation::from_json(bad, *task), UsageError);
  const auto back = PointPopulation::from_json(j, *task);
  ASSERT_EQ(back.keys().size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(back.keys()[k], pop.keys()[k]);
}

TEST(AcrobotSpread, CircularDeviationCoverageAndDistinctPoints) {
  const auto task = generalization(5);
  const Starts& starts = *task->starts();
  const double pi = std::numbers::pi;
  // The test starts are k·2π/200; within 2 × 0.05 rad of start 10 lie starts 7 … 13 (3 × 0.0314 ≤ 0.1 < 4 × 0.0314),
  // all non-trivial: 7 of the 181 counted starts.
  const std::vector<Point> near10{Point{{10 * 2 * pi / 200}}, Point{{10 * 2 * pi / 200}}};
  EXPECT_DOUBLE_EQ(*test_coverage(starts, near10), 7.0 / 181.0);
  EXPECT_EQ(distinct_points(near10), 1u);
  const auto spread = starts.spread(near10);
  ASSERT_EQ(spread.size(), 1u);
  EXPECT_EQ(spread[0].first, "points_theta1_sd");
  EXPECT_NEAR(spread[0].second, 0.0, 1e-7);
  // Two points ± 0.3 rad about 2π: θ1 wraps, R = cos 0.3, s.d. √(−2 ln cos 0.3) ≈ 0.3023.
  const std::vector<Point> wrap{Point{{0.3}}, Point{{2 * pi - 0.3}}};
  EXPECT_NEAR(starts.spread(wrap)[0].second, std::sqrt(-2 * std::log(std::cos(0.3))), 1e-12);
  EXPECT_NEAR(starts.distance(wrap[0], wrap[1]), 0.6, 1e-12);
  EXPECT_EQ(distinct_points(wrap), 2u);
}

TEST(UniqueBids, EverySymbiontBidsUnlikeEveryOther) {
  const auto task = generalization(20);
  auto unique_pairs = [&](bool unique) {
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, 3};
    const Params p =
        sbb_params(small({{"unique_bids", {unique ? "true" : "false", "t"}}, {"bid_profile_size", {"12", "t"}}}));
    Sbb sbb(settings(1).bind(p), p);
    sbb.initialize(ctx);
    // The profile states a unique run uses, drawn here too for the run without (from the run that has them).
    int duplicates = 0;
    for (int g = 0; g < 4; ++g) {
      sbb.run_generation(ctx, g);
      if (!unique) continue;
      EXPECT_EQ(sbb.profile_states().size(), 12u);
    }
    static std::vector<std::vector<double>> states;
    if (unique) states = sbb.profile_states();
    std::vector<std::vector<double>> profiles;
    for (const auto& [id, s] : sbb.symbionts()) {
      std::vector<double> bids;
      bids.reserve(states.size());
      for (const auto& state : states) bids.push_back(lgp::execute(s.program, state));
      for (const auto& other : profiles) {
        bool same = true;
        for (std::size_t i = 0; i < bids.size(); ++i) same = same && std::abs(bids[i] - other[i]) <= 1e-5;
        duplicates += same ? 1 : 0;
      }
      profiles.push_back(std::move(bids));
    }
    return duplicates;
  };
  EXPECT_EQ(unique_pairs(true), 0);
  // Without the switch the same run has duplicate bidders (programs that bid a constant 0, clones whose mutation
  // touched only introns).
  EXPECT_GT(unique_pairs(false), 0);
}

TEST(Prune, MembersThatNeverWonLeaveAndOutcomesStay) {
  // One generation (its last): every host's training episodes are those from the current points, so the members
  // that ever won are found by replaying them here. Pruning happens after selection, so the hosts of the run
  // without pruning are the same hosts before it.
  const auto task = generalization(60);
  auto run = [&](bool prune) {
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, 21};
    const Params p = sbb_params(small({{"prune", {prune ? "true" : "false", "t"}}, {"generations", {"1", "t"}}}));
    auto sbb = std::make_unique<Sbb>(settings(1).bind(p), p);
    sbb->initialize(ctx);
    sbb->run_generation(ctx, 0);
    return sbb;
  };
  const auto plain = run(false);
  const auto pruned = run(true);
  ASSERT_EQ(plain->hosts().size(), pruned->hosts().size());
  const auto points = plain->points().values();
  int removed = 0;
  for (std::size_t h = 0; h < plain->hosts().size(); ++h) {
    const auto& before = plain->hosts()[h];
    const auto& after = pruned->hosts()[h];
    ASSERT_EQ(before.id, after.id);
    const auto won = winners(*task, *before.policy, points);
    std::vector<std::uint64_t> expected;
    std::set<int> actions;
    for (std::size_t m = 0; m < before.members.size(); ++m) {
      if (won.contains(m)) expected.push_back(before.members[m]);
    }
    for (auto id : after.members) actions.insert(pruned->symbionts().at(id).action);
    // Every winner stays; a member that never won stays only to keep two members and two actions.
    for (auto id : expected)
      EXPECT_NE(std::find(after.members.begin(), after.members.end(), id), after.members.end()) << "host " << after.id;
    for (auto id : after.members) {
      if (std::find(expected.begin(), expected.end(), id) == expected.end()) {
        EXPECT_TRUE(after.members.size() == 2 || actions.size() == 2) << "host " << after.id << " kept a loser";
      }
    }
    removed += static_cast<int>(before.members.size() - after.members.size());
    // The pruned host acts as before on its training episodes.
    const auto a = run_episodes(*task, *before.policy, points);
    const auto b = run_episodes(*task, *after.policy, points);
    for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k].fitness, b[k].fitness);
  }
  EXPECT_GT(removed, 0);
}

TEST(FreezeChampion, TheLevelChampionIsAmongTheMetaActions) {
  const auto task = generalization(30);
  for (const bool freeze : {false, true}) {
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, 9};
    const Params p =
        sbb_params(small({{"freeze_champion", {freeze ? "true" : "false", "t"}}, {"generations", {"3", "t"}}}), 2);
    Sbb sbb(settings(2).bind(p), p);
    sbb.initialize(ctx);
    for (int g = 0; g < 3; ++g) sbb.run_generation(ctx, g);
    const auto champion = dynamic_cast<const PolicyTree&>(sbb.champion()).root().id;
    bool survived = false;
    for (const auto& h : sbb.hosts()) survived = survived || h.id == champion;
    sbb.run_generation(ctx, 3);  // level 1 begins: level 0 is frozen
    const auto& frozen = sbb.frozen().at(0);
    bool held = false;
    for (const auto& node : frozen) held = held || node.id == champion;
    EXPECT_EQ(held, survived || freeze);
    EXPECT_EQ(frozen.size(), survived || !freeze ? 10u : 11u);
    EXPECT_EQ(sbb.summary_fields().at("level_champions_frozen"), nlohmann::json::array({survived || freeze}));
  }
}

TEST(CodeFamily, SettingsOffByDefaultAndBadCombinationsRefused) {
  const auto s = settings(1).defaults();
  EXPECT_TRUE(s.point_rules.is_default());
  EXPECT_FALSE(s.points_per_level || s.unique_bids || s.prune || s.freeze_champion);
  const auto r = test::run_cli({"run", test::source_path("configs/quick/acrobot_generalization_neat.yaml").string(),
                                "--set", "algorithm.fresh_points=true", "--set", "algorithm.point_gap=0", "--set",
                                "algorithm.point_fresh=0.1", "--out", "/nonexistent/never"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("point_fresh"), std::string::npos) << r.err;
  const auto q = test::run_cli({"run", test::source_path("configs/quick/acrobot_generalization_sbb.yaml").string(),
                                "--set", "algorithm.point_parent=best", "--out", "/nonexistent/never"});
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_NE(q.err.find("point_parent"), std::string::npos) << q.err;
}

namespace {

// Each {arm, config, paper} of `cases`: configs/<config> runs what the study's arm ran (the same task and algorithm,
// parameter for parameter), and the paper's configs/<paper> differs from it.
void expect_configs_run_the_arms(const std::string& study_file, const std::vector<std::array<std::string, 3>>& cases) {
  const auto study = plan_study(load_study(test::source_path("configs/" + study_file)),
                                std::filesystem::path("/nonexistent/never"), 1, test::registry());
  const auto arm_identity = [&](const std::string& name) {
    for (const auto& run : study.runs)
      if (study.spec.arms[run.arm].name == name) return nlohmann::json::parse(run.identity);
    ADD_FAILURE() << name;
    return nlohmann::json();
  };
  const auto config_identity = [](const std::string& file) {
    RunOptions options;
    options.config = test::source_path("configs/" + file);
    options.seed = 1;
    options.out = "/nonexistent/never";
    return nlohmann::json::parse(run_identity(plan_experiment(options, test::registry()).runs.front().config));
  };
  for (const auto& [arm, file, faithful] : cases) {
    SCOPED_TRACE(file);
    const auto want = arm_identity(arm), got = config_identity(file), paper = config_identity(faithful);
    bool differs = false;
    for (const char* part : {"task", "task_params", "algorithm", "algorithm_params"}) {
      EXPECT_EQ(got.at(part), want.at(part)) << part;
      differs = differs || got.at(part) != paper.at(part);
    }
    EXPECT_TRUE(differs) << "the same experiment as " << faithful;
  }
}

}  // namespace

TEST(CodeFamily, TheShippedConfigsAreTheStudysAllFiveArms) {
  // configs/paper/acrobot_generalization_{sbb,hsbb,neat}_code_family.yaml run what the code-family study's arms
  // sbb0_all, sbb1_all and neat_all ran.
  expect_configs_run_the_arms(
      "paper/study_generalization_code_family.yaml",
      {{"sbb0_all", "paper/acrobot_generalization_sbb_code_family.yaml", "paper/acrobot_generalization_sbb.yaml"},
       {"sbb1_all", "paper/acrobot_generalization_hsbb_code_family.yaml", "paper/acrobot_generalization_hsbb.yaml"},
       {"neat_all", "paper/acrobot_generalization_neat_code_family.yaml", "paper/acrobot_generalization_neat.yaml"}});
}

TEST(CodeFamily, TheShippedEnergyConfigsAreTheEnergyStudysArms) {
  // configs/beyond/acrobot_generalization_{sbb,hsbb}_energy.yaml run the energy study's arms sbb0_e and sbb1_all_e.
  expect_configs_run_the_arms(
      "beyond/study_generalization_energy.yaml",
      {{"sbb0_e", "beyond/acrobot_generalization_sbb_energy.yaml", "paper/acrobot_generalization_sbb.yaml"},
       {"sbb1_all_e", "beyond/acrobot_generalization_hsbb_energy.yaml",
        "paper/acrobot_generalization_hsbb_code_family.yaml"}});
}

TEST(CodeFamily, TheShippedTruckBearingConfigsAreTheBearingStudysArms) {
  // configs/beyond/truck_hsbb_bearing.yaml and truck_hsbb_code_family_bearing.yaml run the truck bearing study's
  // arms hsbb_b and hsbb_cf_b (a plug-in task).
  expect_configs_run_the_arms("beyond/study_truck_bearing.yaml",
                              {{"hsbb_b", "beyond/truck_hsbb_bearing.yaml", "truck/hsbb_uniform.yaml"},
                               {"hsbb_cf_b", "beyond/truck_hsbb_code_family_bearing.yaml", "truck/hsbb_uniform.yaml"}});
}

TEST(SpreadColumns, GenerationsCsvAndTrainingPointsSurviveAResume) {
  test::TempDir dir;
  const auto config = test::source_path("configs/quick/acrobot_generalization_sbb.yaml").string();
  // Small populations and short episodes, so that the sanitizer build runs it in seconds too.
  const std::vector<std::string> sets{
      "--set",  "algorithm.generations=20",      "--set", "experiment.points_every=5",
      "--set",  "experiment.checkpoint_every=5", "--set", "algorithm.host_population=20",
      "--set",  "algorithm.host_gap=10",         "--set", "algorithm.point_population=12",
      "--set",  "algorithm.point_gap=3",         "--set", "task.max_steps=40",
      "--quiet"};
  auto args = [&](const std::string& out) {
    std::vector<std::string> a{"run", config, "--out", (dir / out).string()};
    a.insert(a.end(), sets.begin(), sets.end());
    return a;
  };
  ASSERT_EQ(test::run_cli(args("whole")).exit_code, 0);
  auto stopped = args("split");
  stopped.insert(stopped.end(), {"--stop-after", "12"});
  ASSERT_EQ(test::run_cli(stopped).exit_code, 130);  // checkpoint at 12, rows of 13 … 15 written after it? none
  ASSERT_EQ(test::run_cli({"run", "--resume", (dir / "split").string(), "--quiet"}).exit_code, 0);
  const std::string points = test::slurp(dir / "whole" / "training_points.csv");
  EXPECT_EQ(points, test::slurp(dir / "split" / "training_points.csv"));
  std::istringstream in(points);
  std::string line;
  int rows = 0;
  std::set<std::string> generations;
  while (std::getline(in, line)) {
    if (rows++ == 0) {
      EXPECT_EQ(line, "generation,point,v0");
      continue;
    }
    generations.insert(line.substr(0, line.find(',')));
  }
  EXPECT_EQ(rows, 1 + 4 * 12);  // generations 5, 10, 15, 20 × 12 points
  EXPECT_EQ(generations, (std::set<std::string>{"5", "10", "15", "20"}));
  const std::string log = test::slurp(dir / "whole" / "generations.csv");
  EXPECT_NE(log.find(",points_distinct,points_test_coverage,points_theta1_sd,"), std::string::npos)
      << log.substr(0, log.find('\n'));
}

TEST(CodeFamily, AllMechanismsGiveTheSameRunAtAnyThreadCount) {
  test::TempDir dir;
  const auto config = test::source_path("configs/quick/acrobot_generalization_sbb.yaml").string();
  auto run = [&](const std::string& out, const std::string& threads) {
    const std::vector<std::string> args{"run",       config,
                                        "--out",     (dir / out).string(),
                                        "--set",     "algorithm.generations=8",
                                        "--set",     "algorithm.levels=2",
                                        "--set",     "algorithm.point_fresh=0.1",
                                        "--set",     "algorithm.point_parent=key",
                                        "--set",     "algorithm.point_removal=key",
                                        "--set",     "algorithm.unique_bids=true",
                                        "--set",     "algorithm.prune=true",
                                        "--set",     "algorithm.points_per_level=true",
                                        "--set",     "algorithm.freeze_champion=true",
                                        "--set",     "algorithm.host_population=20",
                                        "--set",     "algorithm.host_gap=10",
                                        "--set",     "algorithm.point_population=12",
                                        "--set",     "algorithm.point_gap=3",
                                        "--set",     "task.max_steps=40",
                                        "--threads", threads,
                                        "--quiet"};
    ASSERT_EQ(test::run_cli(args).exit_code, 0);
  };
  run("one", "1");
  run("two", "2");
  EXPECT_EQ(test::generations_without_wall(dir / "one" / "generations.csv"),
            test::generations_without_wall(dir / "two" / "generations.csv"));
  EXPECT_EQ(test::slurp(dir / "one" / "champion.json"), test::slurp(dir / "two" / "champion.json"));
  EXPECT_EQ(test::slurp(dir / "one" / "population_test.csv"), test::slurp(dir / "two" / "population_test.csv"));
}
