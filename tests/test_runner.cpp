// The experiment runner end to end through `neuroevo run`: output files, determinism across threads, resume after a
// stop (including a real Ctrl-C), and bad input that leaves nothing half-written.
#include <gtest/gtest.h>

#include <csignal>

#include <sstream>

#include <fmt/format.h>

#include "support/cli.hpp"

using neuroevo::test::comparable_summary;
using neuroevo::test::read_json_file;
using neuroevo::test::run_cli;
using neuroevo::test::slurp;
using neuroevo::test::TempDir;

namespace {

const char* kConfig = R"(experiment:
  name: runner_test
  seed: 4
  checkpoint_every: 5
task:
  name: acrobot_swingup
  max_steps: 120
algorithm:
  name: random_search
  generations: 12
  samples: 6
  points: 10
)";

// generations.csv without the wall-time column.
std::string log_without_wall(const std::filesystem::path& dir) {
  std::istringstream in(slurp(dir / "generations.csv"));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

// Two runs that must have come out the same: summary (wall time aside), champion and per-generation log.
void expect_same_run(const std::filesystem::path& a, const std::filesystem::path& b) {
  EXPECT_EQ(comparable_summary(a), comparable_summary(b));
  EXPECT_EQ(slurp(a / "champion.json"), slurp(b / "champion.json"));
  EXPECT_EQ(log_without_wall(a), log_without_wall(b));
}

// Batches of one episode (a vector register with one lane in use) and of five, at 2 threads: the same run as `ref`.
void expect_same_at_batch_widths_1_and_5(const std::filesystem::path& cfg, const std::filesystem::path& ref,
                                         const std::filesystem::path& dir) {
  for (const char* width : {"1", "5"}) {
    const auto out = dir / (std::string("w") + width);
    ASSERT_EQ(run_cli({"run", cfg.string(), "--out", out.string(), "--threads", "2", "--quiet", "--set",
                       std::string("experiment.batch_width=") + width})
                  .exit_code,
              0);
    expect_same_run(ref, out);
  }
}

int rows(const std::filesystem::path& csv) {
  const auto text = slurp(csv);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 1;
}

}  // namespace

TEST(Runner, WritesEveryOutputFile) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kConfig);
  const auto out = dir / "out";
  const auto r = run_cli({"run", cfg.string(), "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"config.yaml", "generations.csv", "champion.json", "summary.json", "checkpoint.json",
                        "champion_trajectory.csv", "champion_test.csv"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  const auto s = read_json_file(out / "summary.json");
  EXPECT_EQ(s.at("algorithm"), "random_search");
  EXPECT_EQ(s.at("task"), "acrobot_swingup");
  EXPECT_EQ(s.at("seed"), 4);
  EXPECT_EQ(s.at("generations"), 12);
  EXPECT_EQ(s.at("levels"), 1);
  EXPECT_EQ(s.at("evaluations"), 12 * 6 * 10);
  EXPECT_LE(s.at("episodes").get<int>(), 12 * 6 * 10);
  EXPECT_LE(s.at("simulation_steps").get<int>(), s.at("episodes").get<int>() * 120);
  EXPECT_GT(s.at("simulation_steps").get<int>(), 0);
  for (const char* k : {"wall_seconds", "champion_fitness", "solved", "evaluations_to_solve", "swing_up_steps",
                        "test_solved", "test_count", "test_counted", "test_champion_solved"})
    EXPECT_TRUE(s.contains(k)) << k;
  EXPECT_EQ(rows(out / "generations.csv"), 12);
  EXPECT_EQ(rows(out / "champion_test.csv"), 200);
  // The Acrobot's declared picture, with the script that draws it (neuroevo.analysis.run).
  const auto pictures = read_json_file(out / "pictures.json");
  ASSERT_EQ(pictures.size(), 1u);
  EXPECT_EQ(pictures[0].at("file"), "trajectory.png");
  EXPECT_TRUE(std::filesystem::exists(pictures[0].at("script").get<std::string>())) << pictures[0];
  // The trajectory is the champion's swing-up episode: as many rows as its decisions.
  const auto e =
      run_cli({"evaluate", (out / "champion.json").string(), "--task", "acrobot_swingup", "--set", "max_steps=120"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto j = nlohmann::json::parse(e.out);
  EXPECT_EQ(j.at("test_solved"), s.at("test_solved"));
  EXPECT_EQ(j.at("swing_up_fitness"), s.at("swing_up_fitness"));
  EXPECT_NE(r.out.find("results in " + out.string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("swing-up: the champion"), std::string::npos) << r.out;
  // The resolved config is a complete, loadable experiment.
  const auto again = run_cli({"run", (out / "config.yaml").string(), "--out", (dir / "again").string(), "--quiet"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(comparable_summary(out), comparable_summary(dir / "again"));
}

TEST(Runner, IdenticalResultsAtOneAndTwoThreads) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kConfig);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "t1").string(), "--threads", "1", "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "t2").string(), "--threads", "2", "--quiet", "--set",
                     "experiment.batch_width=3"})
                .exit_code,
            0);
  expect_same_run(dir / "t1", dir / "t2");
  // A different seed gives a different run.
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "s5").string(), "--seed", "5", "--quiet"}).exit_code, 0);
  EXPECT_NE(slurp(dir / "t1" / "champion.json"), slurp(dir / "s5" / "champion.json"));
}

TEST(Runner, ResumeAfterAStopEndsWithTheSameResult) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kConfig);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "full").string(), "--quiet"}).exit_code, 0);
  const auto part = dir / "part";
  const auto stop = run_cli({"run", cfg.string(), "--out", part.string(), "--stop-after", "7", "--quiet"});
  EXPECT_EQ(stop.exit_code, 130);
  EXPECT_NE(stop.err.find("neuroevo run --resume " + part.string()), std::string::npos) << stop.err;
  EXPECT_FALSE(std::filesystem::exists(part / "summary.json"));
  EXPECT_EQ(read_json_file(part / "checkpoint.json").at("generation"), 7);
  EXPECT_EQ(rows(part / "generations.csv"), 7);
  const auto resume = run_cli({"run", "--resume", part.string(), "--threads", "1", "--quiet"});
  ASSERT_EQ(resume.exit_code, 0) << resume.err;
  expect_same_run(dir / "full", part);
  // Resuming a finished run changes nothing.
  const auto before = slurp(part / "summary.json");
  ASSERT_EQ(run_cli({"run", "--resume", part.string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(slurp(part / "summary.json"), before);
}

TEST(Runner, CtrlCCheckpointsAndTheResumedRunMatches) {
  TempDir dir;
  // 500 generations (under a second in release, two minutes under the sanitizers), interrupted by a real SIGINT.
  const std::string config = std::string(kConfig) + "  # long enough to interrupt\n";
  const auto cfg = dir.write("c.yaml", config);
  const std::vector<std::string> sets{"--set", "algorithm.generations=500", "--set", "algorithm.samples=10", "--quiet"};
  std::vector<std::string> full_args{"run", cfg.string(), "--out", (dir / "full").string()};
  full_args.insert(full_args.end(), sets.begin(), sets.end());
  ASSERT_EQ(run_cli(full_args).exit_code, 0);

  // The interrupt comes once the run is under way (its first generations logged), as `timeout -s INT` sends it:
  // twice at once (to the process and to its process group). That is one request: the run still checkpoints.
  const auto part = dir / "part";
  std::vector<std::string> args{"run", cfg.string(), "--out", part.string()};
  args.insert(args.end(), sets.begin(), sets.end());
  neuroevo::test::BackgroundCli run(args);
  ASSERT_TRUE(neuroevo::test::BackgroundCli::wait_until(
      [&] { return std::filesystem::exists(part / "generations.csv") && rows(part / "generations.csv") >= 3; }));
  run.signal(SIGINT);
  run.signal(SIGINT);
  ASSERT_EQ(run.wait(), 130);  // exited (not killed by the second signal) after a checkpoint
  EXPECT_FALSE(std::filesystem::exists(part / "summary.json"));
  const int stopped_at = read_json_file(part / "checkpoint.json").at("generation").get<int>();
  EXPECT_GT(stopped_at, 0);
  EXPECT_LT(stopped_at, 500);
  EXPECT_EQ(rows(part / "generations.csv"), stopped_at);
  ASSERT_EQ(run_cli({"run", "--resume", part.string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(comparable_summary(dir / "full"), comparable_summary(part));
}

TEST(Runner, BadInputLeavesNothingHalfWritten) {
  TempDir dir;
  const auto out = dir / "out";
  // A wrong key: exit 2, message names file, line and key, and no output folder appears.
  const auto bad = dir.write("bad.yaml",
                             "task:\n  name: acrobot_swingup\nalgorithm:\n  name: random_search\n"
                             "  generation: 3\n");
  auto r = run_cli({"run", bad.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad.string() + ":5: algorithm 'random_search' key 'generation': unknown key"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // A wrong type from --set.
  const auto cfg = dir.write("c.yaml", kConfig);
  r = run_cli({"run", cfg.string(), "--out", out.string(), "--set", "algorithm.samples=many"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set algorithm.samples=many: algorithm 'random_search' key 'samples': expected an integer"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // An out-of-range value.
  r = run_cli({"run", cfg.string(), "--out", out.string(), "--set", "task.p_pf=1.5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("value 1.5 is out of range [0, 1]"), std::string::npos) << r.err;
  // A parameter combination the task rejects.
  r = run_cli({"run", cfg.string(), "--out", out.string(), "--set", "task.lc=2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lc (2) must not exceed the link length l1 (1)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // An output folder that already holds a run is never overwritten.
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", out.string(), "--quiet"}).exit_code, 0);
  const auto summary = slurp(out / "summary.json");
  r = run_cli({"run", cfg.string(), "--out", out.string(), "--seed", "9"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("already holds files"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "summary.json"), summary);
}

TEST(Runner, CorruptOrForeignCheckpointsAreRefused) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kConfig);
  const auto part = dir / "part";
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", part.string(), "--stop-after", "5", "--quiet"}).exit_code, 130);
  const auto good = slurp(part / "checkpoint.json");

  dir.write("part/checkpoint.json", good.substr(0, good.size() / 2));
  auto r = run_cli({"run", "--resume", part.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("checkpoint.json: corrupt checkpoint"), std::string::npos) << r.err;

  auto j = nlohmann::json::parse(good);
  j["algorithm"].erase("points");
  dir.write("part/checkpoint.json", j.dump());
  r = run_cli({"run", "--resume", part.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("corrupt checkpoint"), std::string::npos) << r.err;

  // A checkpoint whose state was written by another config than the one it records.
  j = nlohmann::json::parse(good);
  auto config = j.at("config").get<std::string>();
  config.replace(config.find("samples: 6"), 10, "samples: 7");
  j["config"] = config;
  dir.write("part/checkpoint.json", j.dump());
  r = run_cli({"run", "--resume", part.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("written by a different config"), std::string::npos) << r.err;
  // The checkpoint, not config.yaml, is the source of truth: an edited config.yaml does not change the run.
  dir.write("part/checkpoint.json", good);
  auto yaml = slurp(part / "config.yaml");
  yaml.replace(yaml.find("samples: 6"), 10, "samples: 7");
  dir.write("part/config.yaml", yaml);
  r = run_cli({"run", "--resume", part.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_json_file(part / "summary.json").at("evaluations"), 12 * 6 * 10);

  r = run_cli({"run", "--resume", (dir / "nowhere").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a run folder"), std::string::npos) << r.err;
  r = run_cli({"run", cfg.string(), "--resume", part.string()});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(Runner, SeveralRunsUseConsecutiveSeeds) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kConfig);
  const auto out = dir / "multi";
  const auto r = run_cli({"run", cfg.string(), "--out", out.string(), "--set", "experiment.runs=2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto runs = read_json_file(out / "runs.json").at("runs");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].at("seed"), 4);
  EXPECT_EQ(runs[1].at("seed"), 5);
  // run-001 is exactly the single run with seed 5.
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "s5").string(), "--seed", "5", "--quiet"}).exit_code, 0);
  EXPECT_EQ(comparable_summary(out / "run-001"), comparable_summary(dir / "s5"));
}

TEST(Runner, AFinishedHierarchicalRunTakesAnotherLevelFromItsCheckpoint) {
  TempDir dir;
  const auto cfg = dir.write("h.yaml", R"(experiment:
  name: extend
  seed: 3
task:
  name: acrobot_swingup
  max_steps: 40
algorithm:
  name: sbb
  levels: 1
  generations: 4
  host_population: 16
  host_gap: 8
  point_population: 12
  point_gap: 3
)");
  // The reference: two levels in one go.
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "two").string(), "--set", "algorithm.levels=2", "--quiet"})
                .exit_code,
            0);
  const auto one = dir / "one";
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", one.string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(read_json_file(one / "summary.json").at("levels"), 1);
  // Another key may not change on resume.
  auto r = run_cli({"run", "--resume", one.string(), "--set", "algorithm.p_md=0.5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a resumed run cannot change these keys"), std::string::npos) << r.err;
  r = run_cli({"run", "--resume", one.string(), "--set", "task.max_steps=50"});
  EXPECT_EQ(r.exit_code, 2);
  // Adding a level continues the finished run and ends exactly where the two-level run ended.
  r = run_cli({"run", "--resume", one.string(), "--set", "algorithm.levels=2", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = read_json_file(one / "summary.json");
  EXPECT_EQ(s.at("levels"), 2);
  EXPECT_EQ(s.at("generations"), 8);
  EXPECT_EQ(comparable_summary(one), comparable_summary(dir / "two"));
  EXPECT_EQ(slurp(one / "champion.json"), slurp(dir / "two" / "champion.json"));
  EXPECT_NE(slurp(one / "config.yaml").find("levels: 2"), std::string::npos);
  EXPECT_NE(slurp(one / "champion.dot").find("level 1 host"), std::string::npos);
}

TEST(Runner, FromAFinishedRunEqualsTheRunFromTheStart) {
  // `run CONFIG --from DIR`: a two-level hsbb run started from a finished one-level sbb run of the same seed ends as
  // the two-level run made from the start; DIR is left as it was. Runs that cannot continue DIR are refused.
  TempDir dir;
  const auto sbb = dir.write("sbb.yaml", R"(experiment:
  name: one_level
  seed: 5
  test_every: 2
task:
  name: acrobot_generalization
  max_steps: 40
  test_points: 20
algorithm:
  name: sbb
  generations: 4
  host_population: 16
  host_gap: 8
  point_population: 12
  point_gap: 3
)");
  const auto hsbb =
      dir.write("hsbb.yaml", "extends: sbb.yaml\nexperiment:\n  name: two_levels\nalgorithm:\n  name: hsbb\n");
  const auto one = dir / "one", two = dir / "two", cont = dir / "cont";
  ASSERT_EQ(run_cli({"run", sbb.string(), "--out", one.string(), "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_cli({"run", hsbb.string(), "--out", two.string(), "--quiet"}).exit_code, 0);
  const std::string source_checkpoint = slurp(one / "checkpoint.json");
  auto r = run_cli({"run", hsbb.string(), "--from", one.string(), "--out", cont.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run(two, cont);
  EXPECT_EQ(read_json_file(cont / "summary.json").at("levels"), 2);
  EXPECT_EQ(slurp(one / "checkpoint.json"), source_checkpoint);
  // The continued run resumes from its own folder like any other.
  r = run_cli({"run", "--resume", cont.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;

  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"--seed", "6"}, "cannot start from this run of 'sbb': experiment.seed differ"},
      {{"--set", "task.max_steps=50"}, "task_params.max_steps differ"},
      {{"--set", "algorithm.p_md=0.5"}, "the algorithm does not accept its parameters"},
      {{"--set", "algorithm.levels=1"}, ""},  // the same run again: allowed, and nothing to add
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto out = dir / fmt::format("bad{}", i);
    std::vector<std::string> args{"run", hsbb.string(), "--from", one.string(), "--out", out.string(), "--quiet"};
    args.insert(args.end(), cases[i].args.begin(), cases[i].args.end());
    r = run_cli(args);
    if (cases[i].message.empty()) {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      continue;
    }
    EXPECT_EQ(r.exit_code, 2) << cases[i].message;
    EXPECT_NE(r.err.find(one.string() + ": a run of algorithm 'hsbb'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(cases[i].message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << cases[i].message;
  }
  // A run that has not finished, a folder without a checkpoint, and --resume with --from.
  const auto partial = dir / "partial";
  ASSERT_EQ(run_cli({"run", sbb.string(), "--out", partial.string(), "--quiet", "--stop-after", "2"}).exit_code, 130);
  r = run_cli({"run", hsbb.string(), "--from", partial.string(), "--out", (dir / "p2").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the run has not finished (continue it with --resume"), std::string::npos) << r.err;
  r = run_cli({"run", hsbb.string(), "--from", (dir / "nowhere").string(), "--out", (dir / "p3").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nowhere: not a run folder with a checkpoint"), std::string::npos) << r.err;
  r = run_cli({"run", "--resume", cont.string(), "--from", one.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--resume and --from: give one"), std::string::npos) << r.err;
}

TEST(Runner, SbbIsIdenticalAtOneAndTwoThreadsAndAfterAResume) {
  TempDir dir;
  const auto cfg = dir.write("s.yaml", R"(experiment:
  name: sbb_determinism
  seed: 8
  checkpoint_every: 3
task:
  name: acrobot_swingup
  max_steps: 60
algorithm:
  name: hsbb
  generations: 5
  host_population: 20
  host_gap: 10
  point_population: 16
  point_gap: 4
)");
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "t1").string(), "--threads", "1", "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "t2").string(), "--threads", "2", "--quiet"}).exit_code, 0);
  expect_same_run(dir / "t1", dir / "t2");
  expect_same_at_batch_widths_1_and_5(cfg, dir / "t1", dir.path());
  // Stopped in the middle of level 1 (generation 7 of 10), then resumed at another thread count.
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "r").string(), "--stop-after", "7", "--quiet"}).exit_code,
            130);
  ASSERT_EQ(run_cli({"run", "--resume", (dir / "r").string(), "--threads", "1", "--quiet"}).exit_code, 0);
  EXPECT_EQ(comparable_summary(dir / "t1"), comparable_summary(dir / "r"));
  EXPECT_EQ(slurp(dir / "t1" / "champion.json"), slurp(dir / "r" / "champion.json"));
  EXPECT_EQ(read_json_file(dir / "t1" / "summary.json").at("levels"), 2);
}

TEST(Runner, ARunKilledBeforeItsFirstCheckpointStartsAgainCleanly) {
  TempDir dir;
  const auto cfg = dir.write("c.yaml", kConfig);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "full").string(), "--quiet"}).exit_code, 0);
  const auto part = dir / "part";
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", part.string(), "--stop-after", "3", "--quiet"}).exit_code, 130);
  std::filesystem::remove(part / "checkpoint.json");  // as if killed after logging 3 generations, before a checkpoint
  ASSERT_EQ(run_cli({"run", "--resume", part.string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(rows(part / "generations.csv"), 12);
  EXPECT_EQ(log_without_wall(dir / "full"), log_without_wall(part));
  EXPECT_EQ(comparable_summary(dir / "full"), comparable_summary(part));
}

TEST(Runner, NeatIsIdenticalAtOneAndTwoThreadsAndAfterAResume) {
  TempDir dir;
  const auto cfg = dir.write("n.yaml", R"(experiment:
  name: neat_determinism
  seed: 6
  checkpoint_every: 2
task:
  name: acrobot_swingup
  max_steps: 60
algorithm:
  name: neat
  generations: 8
  population: 40
  point_population: 12
  point_gap: 3
  compatibility_threshold: 1.5
)");
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "t1").string(), "--threads", "1", "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "t2").string(), "--threads", "2", "--quiet"}).exit_code, 0);
  expect_same_run(dir / "t1", dir / "t2");
  expect_same_at_batch_widths_1_and_5(cfg, dir / "t1", dir.path());
  EXPECT_EQ(read_json_file(dir / "t1" / "summary.json").at("evaluations"), 8 * 40 * 12);
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "r").string(), "--stop-after", "5", "--quiet"}).exit_code,
            130);
  ASSERT_EQ(run_cli({"run", "--resume", (dir / "r").string(), "--quiet"}).exit_code, 0);
  EXPECT_EQ(comparable_summary(dir / "t1"), comparable_summary(dir / "r"));
  EXPECT_EQ(slurp(dir / "t1" / "champion.json"), slurp(dir / "r" / "champion.json"));
  // The champion genome reloads and plays the same.
  const auto e = run_cli(
      {"evaluate", (dir / "t1" / "champion.json").string(), "--task", "acrobot_swingup", "--set", "max_steps=60"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(nlohmann::json::parse(e.out).at("test_solved"),
            read_json_file(dir / "t1" / "summary.json").at("test_solved"));
}

TEST(Runner, ACheckpointWrittenBeforeAKeyExistedResumesAsTheSameRun) {
  // A checkpoint of an older version has no entry for a key its schema gained since; at its default the key keeps
  // the old behaviour, so the run resumes and ends as an uninterrupted one. A key the run did set is not excused.
  TempDir dir;
  const auto cfg = dir.write("n.yaml", R"(experiment:
  name: new_key
  seed: 6
  checkpoint_every: 2
task:
  name: acrobot_swingup
  max_steps: 60
algorithm:
  name: neat
  generations: 6
  population: 30
  point_population: 8
  point_gap: 2
)");
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", (dir / "full").string(), "--quiet"}).exit_code, 0);
  for (const std::string key : {"fresh_points", "max_steps", "population"}) {
    const auto part = dir / ("part_" + key);
    ASSERT_EQ(run_cli({"run", cfg.string(), "--out", part.string(), "--stop-after", "3", "--quiet"}).exit_code, 130);
    auto cp = read_json_file(part / "checkpoint.json");
    auto identity = nlohmann::json::parse(cp.at("identity").get<std::string>());
    auto& section = identity.at(key == "max_steps" ? "task_params" : "algorithm_params");
    ASSERT_TRUE(section.contains(key));
    section.erase(key);
    cp["identity"] = identity.dump();
    if (key == "fresh_points") {  // as an older version wrote it: its config had no such line either
      auto config = cp.at("config").get<std::string>();
      const auto at = config.find("  fresh_points: false\n");
      ASSERT_NE(at, std::string::npos) << config;
      cp["config"] = config.erase(at, std::string("  fresh_points: false\n").size());
    }
    dir.write("part_" + key + "/checkpoint.json", cp.dump());
    const auto r = run_cli({"run", "--resume", part.string(), "--quiet"});
    if (key == "fresh_points") {  // NEAT's setting left at its default
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(comparable_summary(dir / "full"), comparable_summary(part));
      EXPECT_EQ(slurp(dir / "full" / "champion.json"), slurp(part / "champion.json"));
      // The resumed run's own checkpoints carry today's identity, with the key.
      EXPECT_TRUE(nlohmann::json::parse(read_json_file(part / "checkpoint.json").at("identity").get<std::string>())
                      .at("algorithm_params")
                      .contains("fresh_points"));
    } else {  // keys the checkpoint's config sets
      EXPECT_EQ(r.exit_code, 2) << key;
      EXPECT_NE(r.err.find("written by a different config"), std::string::npos) << r.err;
    }
  }
}
