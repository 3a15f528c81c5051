// The champion rule (neuroevo/champion.hpp): which candidate each rule names, that it only names the champion (the
// populations of SBB and NEAT are the same under every rule), and the errors of a rule a task cannot support.
#include <gtest/gtest.h>

#include <tuple>

#include "neat/neat.hpp"
#include "neuroevo/champion.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/config.hpp"
#include "sbb/sbb.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace neuroevo;

namespace {

std::vector<IdentifiedPoint> identified(const std::vector<Point>& points) {
  std::vector<IdentifiedPoint> out;
  for (std::size_t k = 0; k < points.size(); ++k) out.push_back({k + 1, points[k]});
  return out;
}

std::vector<double> means(const OutcomeTable& t) {
  std::vector<double> m;
  for (std::size_t c = 0; c < t.num_candidates; ++c) m.push_back(t.mean_fitness(c));
  return m;
}

// What the success_point rule compares first, for a policy's episode from the success point.
std::tuple<bool, int, double> episode_key(const Outcome& o) {
  return {o.solved, o.solved ? -o.steps : 0, o.fitness};
}

// The champion's episode from the task's success point is at least as good as each of `others`'.
void expect_best_from_success_point(const Task& task, const Evaluator& ev, const Policy& champion,
                                    std::vector<const Policy*> others, int generation) {
  const Point sp = *task.success_point();
  others.insert(others.begin(), &champion);
  const auto outcomes = ev.judge(others, std::span<const Point>(&sp, 1));
  for (std::size_t i = 1; i < outcomes.size(); ++i)
    EXPECT_GE(episode_key(outcomes[0]), episode_key(outcomes[i])) << "generation " << generation << ", other " << i;
}

std::unique_ptr<Task> short_swingup() {
  return test::make_task("acrobot_swingup", {{"max_steps", {"40", "t"}}});
}

}  // namespace

TEST(ChampionRule, EachRuleNamesItsCandidate) {
  const auto task = test::make_task("acrobot_swingup");
  const Point sp = *task->success_point();
  const auto points = identified({Point{{1.0}}, sp, Point{{2.0}}});
  // Candidates × points (fitness, solved, steps).
  OutcomeTable t{5, 3, {}};
  t.outcomes = {
      {0.9, false, 200}, {0.5, false, 200}, {0.9, false, 200},  // 0: the best mean (0.767)
      {0.1, false, 200}, {0.8, true, 90},   {0.1, false, 200},  // 1: solves the success point in 90
      {0.0, false, 200}, {0.7, true, 80},   {0.0, false, 200},  // 2: solves it in 80, at a lower fitness
      {0.6, true, 50},   {0.2, false, 200}, {0.6, true, 60},    // 3: solves two points, not the success point
      {0.0, false, 200}, {0.7, true, 80},   {0.0, false, 200},  // 4: as 2, later
  };
  const auto m = means(t);
  EXPECT_EQ(choose_champion(ChampionRule::Mean, t, points, *task, m), 0u);
  EXPECT_EQ(choose_champion(ChampionRule::SuccessPoint, t, points, *task, m), 2u);
  EXPECT_EQ(choose_champion(ChampionRule::Solved, t, points, *task, m), 3u);

  // Among equal episodes the mean decides, then the earlier candidate.
  t.outcomes[3 * 4 + 0].fitness = 0.05;  // candidate 4's mean: 0.25 > candidate 2's 0.233
  EXPECT_EQ(choose_champion(ChampionRule::SuccessPoint, t, points, *task, means(t)), 4u);
  // Without the success point among the points, the mean's champion.
  const auto others = identified({Point{{1.0}}, Point{{1.5}}, Point{{2.0}}});
  EXPECT_EQ(choose_champion(ChampionRule::SuccessPoint, t, others, *task, means(t)),
            choose_champion(ChampionRule::Mean, t, others, *task, means(t)));
  // Equal means: the earlier candidate, as SBB's and NEAT's champion always was.
  const std::vector<double> flat(5, 0.5);
  EXPECT_EQ(choose_champion(ChampionRule::Mean, t, points, *task, flat), 0u);
  EXPECT_THROW(choose_champion(ChampionRule::Solved, t, points, *task, std::vector<double>(4, 0.0)),
               std::invalid_argument);
}

TEST(ChampionRule, SbbRunsTheSamePopulationsAndNamesTheBestSwingUp) {
  const auto task = short_swingup();
  auto run = [&](const std::string& rule, auto&& each_generation) {
    const GivenValues given{{"host_population", {"20", "t"}},
                            {"host_gap", {"10", "t"}},
                            {"point_population", {"12", "t"}},
                            {"point_gap", {"3", "t"}},
                            {"champion", {rule, "t"}}};
    const Params p = sbb::settings(1).params().resolve(given, "sbb");
    sbb::Sbb sbb(sbb::settings(1).bind(p), p);
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, 5};
    sbb.initialize(ctx);
    for (int g = 0; g < 8; ++g) {
      sbb.run_generation(ctx, g);
      each_generation(g, sbb, ev);
    }
  };
  std::vector<std::vector<std::vector<std::uint64_t>>> hosts_by_mean;
  run("mean", [&](int, const sbb::Sbb& s, const Evaluator&) {
    std::vector<std::vector<std::uint64_t>> hosts;
    for (const auto& h : s.hosts()) hosts.push_back(h.members);
    hosts_by_mean.push_back(hosts);
  });
  run("success_point", [&](int g, const sbb::Sbb& s, const Evaluator& ev) {
    std::vector<std::vector<std::uint64_t>> hosts;
    for (const auto& h : s.hosts()) hosts.push_back(h.members);
    EXPECT_EQ(hosts, hosts_by_mean[static_cast<std::size_t>(g)]) << "generation " << g;
    // The champion's episode from the hanging start is at least as good as every surviving host's.
    std::vector<const Policy*> hosts_now;
    for (const auto& h : s.hosts()) hosts_now.push_back(h.policy.get());
    expect_best_from_success_point(*task, ev, s.champion(), hosts_now, g);
  });
}

TEST(ChampionRule, TheRulesNameDifferentHostsOfTheSameSbbRun) {
  // Both rules on the same generations: the success point's champion differs from the mean's in some of them (else
  // the rule would be a name only), and the mean rule is today's champion.
  const auto task = short_swingup();
  const GivenValues given{{"host_population", {"20", "t"}},
                          {"host_gap", {"10", "t"}},
                          {"point_population", {"12", "t"}},
                          {"point_gap", {"3", "t"}}};
  const Params p = sbb::settings(1).params().resolve(given, "sbb");
  sbb::Sbb sbb(sbb::settings(1).bind(p), p);
  Evaluator ev(*task, 2);
  RunContext ctx{*task, ev, 5};
  sbb.initialize(ctx);
  int differ = 0;
  for (int g = 0; g < 8; ++g) {
    sbb.run_generation(ctx, g);
    std::vector<Candidate> candidates;
    for (const auto& h : sbb.hosts()) candidates.push_back({h.id, h.policy.get()});
    const auto points = sbb.points().points();
    const OutcomeTable t = ev.evaluate(candidates, points);  // cached: no episode is replayed
    const auto m = means(t);
    differ += choose_champion(ChampionRule::Mean, t, points, *task, m) !=
                      choose_champion(ChampionRule::SuccessPoint, t, points, *task, m)
                  ? 1
                  : 0;
  }
  EXPECT_GT(differ, 0);
}

TEST(ChampionRule, NeatRunsTheSamePopulationsAndNamesTheBestSwingUp) {
  const auto task = short_swingup();
  std::vector<std::vector<std::pair<std::uint64_t, double>>> by_mean;
  auto run = [&](const std::string& rule, bool record) {
    const GivenValues given{{"population", {"40", "t"}},
                            {"point_population", {"10", "t"}},
                            {"point_gap", {"2", "t"}},
                            {"champion", {rule, "t"}}};
    neat::Neat neat(neat::settings().bind(neat::settings().params().resolve(given, "neat")));
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, 7};
    neat.initialize(ctx);
    for (int g = 0; g < 6; ++g) {
      neat.run_generation(ctx, g);
      std::vector<std::pair<std::uint64_t, double>> genomes;
      for (const auto& o : neat.organisms()) genomes.emplace_back(o.id, o.fitness);
      if (record) {
        by_mean.push_back(genomes);
        continue;
      }
      EXPECT_EQ(genomes, by_mean[static_cast<std::size_t>(g)]) << "generation " << g;
      std::vector<const Policy*> genomes_now;
      for (const auto& o : neat.organisms()) genomes_now.push_back(o.policy.get());
      expect_best_from_success_point(*task, ev, neat.champion(), genomes_now, g);
    }
  };
  run("mean", true);
  run("success_point", false);
}

TEST(ChampionRule, ATaskWithoutASuccessPointAndAnUnknownRuleAreRefused) {
  struct NoGoal final : Task {
    int observation_size() const override { return 1; }
    ActionSpace action_space() const override { return ActionSpace::discrete({0, 1}); }
    int max_steps() const override { return 1; }
    std::unique_ptr<EpisodeBatch> start(std::span<const Point>) const override { return nullptr; }
  } task;
  EXPECT_NO_THROW(check_champion_rule(ChampionRule::Mean, task, "sbb"));
  EXPECT_NO_THROW(check_champion_rule(ChampionRule::Solved, task, "sbb"));
  try {
    check_champion_rule(ChampionRule::SuccessPoint, task, "neat");
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("neat: champion: success_point"), std::string::npos) << e.what();
  }
  const auto r = test::run_cli({"run", test::source_path("configs/quick/acrobot_swingup_sbb.yaml").string(), "--set",
                                "algorithm.champion=fastest", "--out", "/nonexistent/never"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("champion"), std::string::npos) << r.err;
}

namespace {

// Starts on a line: initial points uniform in [0, 10); a point below 1 does not count (as the Acrobot's trivial
// starts do not).
class LineStarts final : public Starts {
 public:
  Point initial_point(Rng& rng) const override { return Point{{rng.uniform(0.0, 10.0)}}; }
  Point offspring_point(std::span<const Point> survivors, Rng& rng) const override {
    return survivors[rng.below(survivors.size())];
  }
  bool test_point_counts(const Point& p) const override { return p.values[0] >= 1.0; }
};

}  // namespace

TEST(ChampionRule, ValidationStartsAreTheRunsOwnDrawsOfTheInitialRoutine) {
  const LineStarts line;
  const auto a = validation_points(line, 50, 3);
  EXPECT_EQ(a.size(), 50u);
  EXPECT_EQ(validation_points(line, 50, 3)[17].point, a[17].point);  // fixed per run
  EXPECT_NE(validation_points(line, 50, 4)[17].point, a[17].point);  // another seed, other starts
  Rng same = Rng::stream(3, {tag("champion/validation")});
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].point, line.initial_point(same)) << k;
    EXPECT_GE(a[k].id, std::uint64_t{1} << 62);  // never a point population's id
  }
}

TEST(ChampionRule, ValidationCountsOnlyTheStartsThatCountThenTheMeans) {
  const LineStarts line;
  const auto points = identified({Point{{0.5}}, Point{{0.7}}, Point{{2.0}}, Point{{5.0}}});
  OutcomeTable v{3, 4, {}};
  v.outcomes = {
      {1.0, true, 5},   {1.0, true, 5},   {0.1, false, 9}, {0.1, false, 9},  // 0: solves only starts that do not count
      {0.25, false, 9}, {0.25, false, 9}, {1.0, true, 5},  {0.0, false, 9},  // 1: solves one that counts
      {0.5, false, 9},  {0.25, false, 9}, {0.0, false, 9}, {1.0, true, 5},   // 2: the same count, a higher mean
  };
  EXPECT_EQ(choose_on_validation(v, points, line, std::vector<double>{0.9, 0.1, 0.1}), 2u);
  v.outcomes[8].fitness = 0.25;  // candidate 2's validation mean now equals candidate 1's: the training mean decides
  EXPECT_EQ(choose_on_validation(v, points, line, std::vector<double>{0.9, 0.1, 0.2}), 2u);
  EXPECT_EQ(choose_on_validation(v, points, line, std::vector<double>{0.9, 0.3, 0.2}), 1u);
}

TEST(ChampionRule, SbbValidatesAtTheLevelsLastGenerationOnly) {
  const auto task = test::make_task("acrobot_generalization", {{"max_steps", {"60", "t"}}});
  constexpr int kValidation = 40;
  struct Generation {
    std::vector<std::vector<std::uint64_t>> hosts;
    std::uint64_t champion = 0;
    std::uint64_t evaluations = 0;
    std::size_t candidates = 0;
  };
  auto run = [&](const std::string& rule) {
    const GivenValues given{{"host_population", {"20", "t"}},
                            {"host_gap", {"10", "t"}},
                            {"point_population", {"12", "t"}},
                            {"point_gap", {"3", "t"}},
                            {"generations", {"4", "t"}},
                            {"champion", {rule, "t"}},
                            {"validation_points", {std::to_string(kValidation), "t"}}};
    const Params p = sbb::settings(1).params().resolve(given, "sbb");
    sbb::Sbb sbb(sbb::settings(1).bind(p), p);
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, 11};
    sbb.initialize(ctx);
    std::vector<Generation> out;
    for (int g = 0; g < 4; ++g) {
      const std::size_t candidates = sbb.hosts().size() + 10;  // the survivors and H_gap children
      sbb.run_generation(ctx, g);
      Generation row{
          {}, dynamic_cast<const sbb::PolicyTree&>(sbb.champion()).root().id, ev.counts().evaluations, candidates};
      for (const auto& h : sbb.hosts()) row.hosts.push_back(h.members);
      out.push_back(row);
    }
    return out;
  };
  const auto by_mean = run("mean");
  const auto by_validation = run("validation");
  for (int g = 0; g < 4; ++g) {
    const auto& m = by_mean[static_cast<std::size_t>(g)];
    const auto& v = by_validation[static_cast<std::size_t>(g)];
    EXPECT_EQ(v.hosts, m.hosts) << "generation " << g;
    if (g < 3) {
      EXPECT_EQ(v.champion, m.champion) << "generation " << g;
      EXPECT_EQ(v.evaluations, m.evaluations) << "generation " << g;
    } else {
      // Every candidate of the last generation played every validation start, each a counted evaluation.
      EXPECT_EQ(v.evaluations - m.evaluations, v.candidates * kValidation);
    }
  }
}

TEST(ChampionRule, BeyondThePaperOptionsDefaultToThePapers) {
  const auto s = sbb::settings(1).defaults();
  EXPECT_EQ(s.champion.rule, ChampionRule::Mean);
  EXPECT_EQ(s.champion.validation_points, 100);
  EXPECT_EQ(s.host_fitness, sbb::Settings::HostFitness::Shared);
  EXPECT_EQ(s.meta_hold, 1);
  EXPECT_EQ(sbb::settings(2).defaults().meta_hold, 1);
  const auto e = experiment_settings().defaults();
  EXPECT_EQ(e.islands.count, 1);
  EXPECT_EQ(e.islands.champion, IslandChampion::Fitness);
  EXPECT_EQ(e.islands.validation_points, 100);
  EXPECT_EQ(neat::settings().defaults().champion.rule, ChampionRule::Mean);
}

TEST(ChampionRule, BeyondOptionsGiveTheSameRunAtAnyThreadCountAndAfterAResume) {
  test::TempDir dir;
  auto args = [&](const std::string& config, const std::string& out, const std::string& threads,
                  const std::vector<std::string>& sets) {
    std::vector<std::string> a{
        "run", test::source_path(config).string(), "--out", (dir / out).string(), "--threads", threads, "--quiet"};
    for (const auto& s : sets) a.insert(a.end(), {"--set", s});
    return a;
  };
  const std::vector<std::string> sbb{"algorithm.generations=3",       "algorithm.levels=2",
                                     "algorithm.champion=validation", "algorithm.validation_points=20",
                                     "algorithm.host_fitness=solved", "algorithm.host_population=20",
                                     "algorithm.host_gap=10",         "algorithm.point_population=12",
                                     "algorithm.point_gap=3",         "task.max_steps=25",
                                     "algorithm.meta_hold=0"};
  const std::vector<std::string> neat{
      "algorithm.generations=3", "algorithm.champion=validation", "algorithm.validation_points=20",
      "algorithm.population=40", "algorithm.point_population=10", "algorithm.point_gap=2",
      "task.max_steps=25"};
  for (const auto& [config, sets] : {std::pair{std::string("configs/quick/acrobot_generalization_sbb.yaml"), sbb},
                                     std::pair{std::string("configs/quick/acrobot_generalization_neat.yaml"), neat}}) {
    const std::string name = config.find("neat") != std::string::npos ? "neat" : "sbb";
    ASSERT_EQ(test::run_cli(args(config, name + "-one", "1", sets)).exit_code, 0);
    ASSERT_EQ(test::run_cli(args(config, name + "-two", "2", sets)).exit_code, 0);
    auto stopped = args(config, name + "-split", "2", sets);
    stopped.insert(stopped.end(), {"--stop-after", "2"});
    ASSERT_EQ(test::run_cli(stopped).exit_code, 130);
    ASSERT_EQ(test::run_cli({"run", "--resume", (dir / (name + "-split")).string(), "--quiet"}).exit_code, 0);
    for (const char* other : {"-two", "-split"}) {
      EXPECT_EQ(test::generations_without_wall(dir / (name + "-one") / "generations.csv"),
                test::generations_without_wall(dir / (name + other) / "generations.csv"))
          << name << other;
      EXPECT_EQ(test::slurp(dir / (name + "-one") / "champion.json"),
                test::slurp(dir / (name + other) / "champion.json"))
          << name << other;
      EXPECT_EQ(test::slurp(dir / (name + "-one") / "champion_test.csv"),
                test::slurp(dir / (name + other) / "champion_test.csv"))
          << name << other;
    }
  }
}
