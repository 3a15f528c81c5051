// Islands (neuroevo/host/islands.hpp): island k is the run of the algorithm on island k's seed (island 0 the run
// without islands), the islands' evaluations add up, the run's champion is the island champion the rule names, and a
// run with islands is the same at any thread count and after a resume, at an island's end or in its middle.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/islands.hpp"
#include "sbb/sbb.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace neuroevo;

namespace {

Params small_sbb() {
  const GivenValues given{{"host_population", {"20", "t"}},
                          {"host_gap", {"10", "t"}},
                          {"point_population", {"12", "t"}},
                          {"point_gap", {"3", "t"}},
                          {"generations", {"6", "t"}}};
  return sbb::settings(1).params().resolve(given, "sbb");
}

std::unique_ptr<Algorithm> make_small_sbb() {
  const Params p = small_sbb();
  return std::make_unique<sbb::Sbb>(sbb::settings(1).bind(p), p);
}

std::vector<std::vector<std::uint64_t>> members(const Algorithm& a) {
  std::vector<std::vector<std::uint64_t>> out;
  for (const auto& h : dynamic_cast<const sbb::Sbb&>(a).hosts()) out.push_back(h.members);
  return out;
}

// What island_champion: success_point compares first.
std::tuple<bool, int, double> episode_key(const Outcome& o) {
  return {o.solved, o.solved ? -o.steps : 0, o.fitness};
}

// generations.csv without its `island` and wall-time columns.
std::string log_without_island(const std::filesystem::path& file) {
  std::istringstream in(test::generations_without_wall(file));
  std::string line, out;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  const auto island = std::find(header.begin(), header.end(), "island") - header.begin();
  const auto strip = [&](const std::string& l) {
    std::stringstream ls(l);
    std::string cell, kept;
    for (long i = 0; std::getline(ls, cell, ','); ++i)
      if (i != island) kept += (kept.empty() ? "" : ",") + cell;
    return kept + "\n";
  };
  out += strip(line);
  while (std::getline(in, line)) out += strip(line);
  return out;
}

}  // namespace

TEST(Islands, EachIslandIsTheRunOnItsSeedAndTheFastestIslandChampionIsNamed) {
  const auto task = test::make_task("acrobot_swingup", {{"max_steps", {"100", "t"}}});
  constexpr std::uint64_t seed = 5;
  constexpr int count = 3;
  // Each island alone: the plain algorithm on island k's seed, with an evaluator of its own.
  std::vector<std::unique_ptr<Algorithm>> alone;
  std::uint64_t alone_evaluations = 0;
  for (int k = 0; k < count; ++k) {
    auto a = make_small_sbb();
    Evaluator ev(*task, 2);
    RunContext ctx{*task, ev, island_seed(seed, k)};
    a->initialize(ctx);
    for (int g = 0; g < a->planned_generations(); ++g) a->run_generation(ctx, g);
    alone_evaluations += ev.counts().evaluations;
    alone.push_back(std::move(a));
  }
  EXPECT_EQ(island_seed(seed, 0), seed);
  EXPECT_NE(island_seed(seed, 1), island_seed(seed, 2));

  Islands islands({count, IslandChampion::SuccessPoint, 100}, make_small_sbb);
  Evaluator ev(*task, 2);
  RunContext ctx{*task, ev, seed};
  islands.initialize(ctx);
  ASSERT_EQ(islands.planned_generations(), count * 6);
  for (int g = 0; g < islands.planned_generations(); ++g) {
    const GenerationReport report = islands.run_generation(ctx, g);
    ASSERT_FALSE(report.extra.empty());
    EXPECT_EQ(report.extra.back(), (std::pair<std::string, double>{"island", g / 6}));
    EXPECT_EQ(islands.islands().size(), static_cast<std::size_t>(g / 6 + 1));
    EXPECT_EQ(islands.chosen().has_value(), g + 1 == islands.planned_generations()) << "generation " << g;
  }
  for (std::size_t k = 0; k < std::size_t{count}; ++k) {
    EXPECT_EQ(members(*islands.islands()[k]), members(*alone[k])) << "island " << k;
    EXPECT_EQ(islands.islands()[k]->champion_fitness(), alone[k]->champion_fitness()) << "island " << k;
  }
  EXPECT_NE(members(*islands.islands()[0]), members(*islands.islands()[1]));
  // Every island's evaluations, and one episode per island champion from the hanging start.
  EXPECT_EQ(ev.counts().evaluations, alone_evaluations + count);
  // The final population: every island's surviving hosts (H_size − H_gap each).
  EXPECT_EQ(islands.population().size(), static_cast<std::size_t>(count) * 10);

  // The named champion's episode from the hanging start is at least as good as every other island champion's.
  const Point sp = *task->success_point();
  std::vector<const Policy*> champions;
  for (const auto& a : islands.islands()) champions.push_back(&a->champion());
  const auto outcomes = ev.judge(champions, std::span<const Point>(&sp, 1));
  const std::size_t chosen = *islands.chosen();
  EXPECT_EQ(&islands.champion(), champions[chosen]);
  for (std::size_t k = 0; k < std::size_t{count}; ++k)
    EXPECT_GE(episode_key(outcomes[chosen]), episode_key(outcomes[k])) << k;
  EXPECT_EQ(islands.champion_fitness(), islands.islands()[chosen]->champion_fitness());
  // The champion's id names the outcome the evaluator holds for it.
  const Policy* champion = &islands.champion();
  const auto id = islands.champion_id();
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(ev.judge(std::span<const Policy* const>(&champion, 1), std::span<const Point>(&sp, 1),
                     std::span<const std::uint64_t>(&*id, 1))
                .front()
                .steps,
            outcomes[chosen].steps);
  EXPECT_EQ(islands.summary_fields().at("champion_island"), chosen);
  EXPECT_EQ(islands.summary_fields().at("islands"), count);

  // The fitness rule names the highest champion fitness.
  Islands by_fitness({count, IslandChampion::Fitness, 100}, make_small_sbb);
  Evaluator ev2(*task, 1);
  RunContext ctx2{*task, ev2, seed};
  by_fitness.initialize(ctx2);
  for (int g = 0; g < by_fitness.planned_generations(); ++g) by_fitness.run_generation(ctx2, g);
  for (const auto& a : alone) EXPECT_GE(by_fitness.champion_fitness(), a->champion_fitness());
  EXPECT_EQ(ev2.counts().evaluations, alone_evaluations);
}

TEST(Islands, ARunWithIslandsIsTheSameAtAnyThreadCountAndAfterAResume) {
  test::TempDir dir;
  // The quick two-level swing-up, small: 2 levels × 5 generations per island.
  const auto cfg =
      dir.write("s.yaml", "extends: " + test::source_path("configs/quick/acrobot_swingup_hsbb.yaml").string() + R"(
experiment: {seed: 8, checkpoint_every: 4}
task: {max_steps: 60}
algorithm: {generations: 5, host_population: 20, host_gap: 10, point_population: 16, point_gap: 4}
)");
  const std::vector<std::string> islands{"--set", "experiment.islands=3",
                                         "--set", "experiment.island_champion=validation",
                                         "--set", "experiment.island_validation_points=12"};
  const auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> a{"run", cfg.string(), "--out", (dir / out).string(), "--quiet"};
    a.insert(a.end(), extra.begin(), extra.end());
    return test::run_cli(a);
  };
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), islands.begin(), islands.end());
    return extra;
  };
  ASSERT_EQ(run("plain", {}).exit_code, 0);
  ASSERT_EQ(run("t1", with({"--threads", "1"})).exit_code, 0);
  ASSERT_EQ(run("t2", with({"--threads", "2"})).exit_code, 0);
  // Stopped where island 0 ends (2 levels × 5 generations) and in the middle of island 1, then resumed.
  for (const char* at : {"10", "13"}) {
    const std::string out = std::string("stop") + at;
    ASSERT_EQ(run(out, with({"--stop-after", at})).exit_code, 130);
    ASSERT_EQ(test::run_cli({"run", "--resume", (dir / out).string(), "--threads", "1", "--quiet"}).exit_code, 0);
  }
  for (const char* other : {"t2", "stop10", "stop13"}) {
    EXPECT_EQ(test::comparable_summary(dir / "t1"), test::comparable_summary(dir / other)) << other;
    EXPECT_EQ(test::slurp(dir / "t1" / "champion.json"), test::slurp(dir / other / "champion.json")) << other;
    EXPECT_EQ(test::generations_without_wall(dir / "t1" / "generations.csv"),
              test::generations_without_wall(dir / other / "generations.csv"))
        << other;
  }
  const auto summary = test::read_json_file(dir / "t1" / "summary.json");
  EXPECT_EQ(summary.at("islands"), 3);
  EXPECT_EQ(summary.at("generations"), 30);
  EXPECT_EQ(summary.at("levels"), 2);
  EXPECT_EQ(summary.at("test_population_size"), 30);  // the last level's surviving hosts of every island
  const auto plain = test::read_json_file(dir / "plain" / "summary.json");
  // Island 0 is the run without islands: its 10 rows of generations.csv are that run's.
  const std::string island_log = log_without_island(dir / "t1" / "generations.csv");
  const std::string plain_log = test::generations_without_wall(dir / "plain" / "generations.csv");
  EXPECT_EQ(island_log.substr(0, plain_log.size()), plain_log);
  EXPECT_EQ(test::csv_rows(dir / "t1" / "generations.csv"), 30u);
  // Three islands cost about three runs, and each champion played the 12 validation starts.
  EXPECT_GT(summary.at("evaluations").get<double>(), 2.5 * plain.at("evaluations").get<double>());
}

TEST(Islands, BadSettingsAndACorruptIslandCheckpointAreRefused) {
  test::TempDir dir;
  const auto xor_config = test::source_path("configs/neat/xor.yaml").string();
  auto r = test::run_cli({"run", xor_config, "--set", "experiment.islands=0", "--out", (dir / "a").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("experiment.islands"), std::string::npos) << r.err;
  r = test::run_cli({"run", xor_config, "--set", "experiment.islands=2", "--set",
                     "experiment.island_champion=validation", "--out", (dir / "b").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("experiment.island_champion: validation"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "b"));

  const auto swingup = test::source_path("configs/quick/acrobot_swingup_sbb.yaml").string();
  const auto out = dir / "c";
  ASSERT_EQ(test::run_cli({"run", swingup, "--set", "experiment.islands=2", "--set", "algorithm.generations=3", "--set",
                           "task.max_steps=30", "--out", out.string(), "--stop-after", "4", "--quiet"})
                .exit_code,
            130);
  auto cp = test::read_json_file(out / "checkpoint.json");
  ASSERT_EQ(cp.at("algorithm").at("islands").size(), 2u);
  cp["algorithm"]["islands"].push_back(cp["algorithm"]["islands"][0]);  // three islands of a run with two
  std::ofstream(out / "checkpoint.json") << cp.dump();
  const auto log = test::slurp(out / "generations.csv");
  r = test::run_cli({"run", "--resume", out.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("checkpoint.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("island states"), std::string::npos) << r.err;
  EXPECT_EQ(test::slurp(out / "generations.csv"), log);
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
}
