// Runs and studies over MPI ranks (built when CMake finds MPI), through the real `mpirun` and the real executable:
// one run at 1, 2 and 3 ranks gives the bits of the one-process run (SBB, hierarchical SBB, NEAT, with the champion
// judged on the test set during the run); a run stopped at K ranks resumes at another K or in one process; SIGTERM to
// rank 0 checkpoints and ends every rank; a study over 2 ranks writes the one-process study's runs.csv, and resumes
// in one process after a SIGTERM; bad input ends every rank with exit code 2.
#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "neuroevo/host/io.hpp"
#include "support/cli.hpp"

using neuroevo::test::comparable_summary;
using neuroevo::test::mpirun_prefix;
using neuroevo::test::read_json_file;
using neuroevo::test::run_cli;
using neuroevo::test::run_cli_with;
using neuroevo::test::slurp;
using neuroevo::test::TempDir;

namespace {

const char* kSbb = R"(experiment:
  name: mpi_sbb
  seed: 5
  checkpoint_every: 3
  test_every: 4
task:
  name: acrobot_swingup
  max_steps: 120
  test_points: 40
algorithm:
  name: sbb
  generations: 14
  host_population: 20
  host_gap: 10
  point_population: 10
  point_gap: 2
)";

const char* kHsbb = R"(experiment:
  name: mpi_hsbb
  seed: 6
  checkpoint_every: 3
task:
  name: acrobot_swingup
  max_steps: 120
  test_points: 30
algorithm:
  name: hsbb
  levels: 2
  generations: 8
  host_population: 16
  host_gap: 8
  point_population: 8
  point_gap: 2
)";

const char* kNeat = R"(experiment:
  name: mpi_neat
  seed: 7
  checkpoint_every: 3
  test_every: 5
task:
  name: acrobot_swingup
  max_steps: 120
  test_points: 30
algorithm:
  name: neat
  generations: 12
  population: 24
  point_population: 10
  point_gap: 2
)";

// generations.csv without its wall-time column.
std::string rows_without_wall(const std::filesystem::path& file) {
  std::istringstream in(slurp(file));
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

nlohmann::json comparable_checkpoint(const std::filesystem::path& dir) {
  auto j = read_json_file(dir / "checkpoint.json");
  j.erase("wall_seconds");
  j.erase("config");  // holds the output folder
  return j;
}

// Everything a run writes, wall times and the output folder aside, is the same bits.
void expect_same_run(const std::filesystem::path& a, const std::filesystem::path& b) {
  EXPECT_EQ(comparable_summary(a), comparable_summary(b)) << b;
  EXPECT_EQ(rows_without_wall(a / "generations.csv"), rows_without_wall(b / "generations.csv")) << b;
  EXPECT_EQ(comparable_checkpoint(a), comparable_checkpoint(b)) << b;
  for (const char* f : {"champion.json", "population_test.csv", "champion_test.csv", "champion_trajectory.csv"})
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << b / f;
}

// The pid of the process holding an output folder's lock (rank 0 of an MPI job).
int holder_pid(const std::filesystem::path& dir) {
  const auto who = neuroevo::FolderLock::holder(dir);
  if (!who) return -1;
  std::smatch m;
  if (!std::regex_search(*who, m, std::regex("process ([0-9]+)"))) return -1;
  return std::stoi(m[1]);
}

}  // namespace

TEST(Mpi, ARunIsBitIdenticalAtOneTwoAndThreeRanks) {
  TempDir dir;
  for (const auto& [name, config] :
       std::vector<std::pair<std::string, const char*>>{{"sbb", kSbb}, {"hsbb", kHsbb}, {"neat", kNeat}}) {
    const auto cfg = dir.write(name + ".yaml", config);
    const auto single = dir / (name + "-single");
    const auto r = run_cli({"run", cfg.string(), "--out", single.string(), "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (int ranks : {1, 2, 3}) {
      const auto out = dir / fmt::format("{}-{}", name, ranks);
      const auto m = run_cli_with(mpirun_prefix(ranks), {"run", cfg.string(), "--out", out.string()});
      ASSERT_EQ(m.exit_code, 0) << m.err;
      expect_same_run(single, out);
      if (ranks > 1) {  // rank 0 says what travelled
        EXPECT_NE(m.err.find(fmt::format("{} ranks × ", ranks)), std::string::npos) << m.err;
        EXPECT_NE(m.err.find("bytes of candidates"), std::string::npos) << m.err;
      }
    }
  }
}

TEST(Mpi, ARunStoppedAtSomeRanksResumesAtOthersOrInOneProcess) {
  TempDir dir;
  const auto cfg = dir.write("sbb.yaml", kSbb);
  const auto full = dir / "full";
  ASSERT_EQ(run_cli({"run", cfg.string(), "--out", full.string(), "--quiet"}).exit_code, 0);
  // Stopped at 2 ranks, continued at 3.
  const auto a = dir / "a";
  auto r = run_cli_with(mpirun_prefix(2), {"run", cfg.string(), "--out", a.string(), "--stop-after", "5"});
  ASSERT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(read_json_file(a / "checkpoint.json").at("generation"), 5);
  r = run_cli_with(mpirun_prefix(3), {"run", "--resume", a.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run(full, a);
  // Stopped at 3 ranks, continued in one process.
  const auto b = dir / "b";
  r = run_cli_with(mpirun_prefix(3), {"run", cfg.string(), "--out", b.string(), "--stop-after", "7"});
  ASSERT_EQ(r.exit_code, 130) << r.err;
  r = run_cli({"run", "--resume", b.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_run(full, b);
}

TEST(Mpi, SigtermToRankZeroCheckpointsAndEndsEveryRank) {
  TempDir dir;
  const auto cfg = dir.write("sbb.yaml", kSbb);
  const std::vector<std::string> sets{"--set", "algorithm.generations=400", "--quiet"};
  const auto full = dir / "full";
  std::vector<std::string> args{"run", cfg.string(), "--out", full.string()};
  args.insert(args.end(), sets.begin(), sets.end());
  ASSERT_EQ(run_cli(args).exit_code, 0);

  const auto part = dir / "part";
  args = {"run", cfg.string(), "--out", part.string()};
  args.insert(args.end(), sets.begin(), sets.end());
  neuroevo::test::BackgroundCli job(args, mpirun_prefix(2));
  ASSERT_TRUE(neuroevo::test::BackgroundCli::wait_until([&] {
    return std::filesystem::exists(part / "generations.csv") &&
           neuroevo::test::csv_rows(part / "generations.csv") >= 2 && holder_pid(part) > 0;
  }));
  // What a scheduler does to the job's processes: rank 0 finishes its generation, checkpoints, tells rank 1.
  ASSERT_EQ(kill(holder_pid(part), SIGTERM), 0);
  EXPECT_EQ(job.wait(), 130);
  EXPECT_FALSE(std::filesystem::exists(part / "summary.json"));
  const int stopped_at = read_json_file(part / "checkpoint.json").at("generation").get<int>();
  EXPECT_GT(stopped_at, 0);
  EXPECT_LT(stopped_at, 400);
  const auto r = run_cli_with(mpirun_prefix(2), {"run", "--resume", part.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(comparable_summary(full), comparable_summary(part));
}

TEST(Mpi, AStudyOverRanksWritesTheOneProcessStudyAndResumesInOneProcess) {
  TempDir dir;
  dir.write("sbb.yaml", kSbb);
  dir.write("neat.yaml", kNeat);
  const auto study = dir.write("study.yaml", R"(name: mpi_tiny
runs: 3
first_seed: 21
arms:
  - {name: sbb, label: SBB, config: sbb.yaml}
  - {name: neat, label: NEAT, config: neat.yaml}
analysis:
  measures: [swing_up_steps, test_champion_solved]
  lower_is_better: [swing_up_steps]
)");
  const auto one = dir / "one";
  auto r = run_cli({"study", study.string(), "--out", one.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto two = dir / "two";
  r = run_cli_with(mpirun_prefix(2), {"study", study.string(), "--out", two.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("study mpi_tiny: 2 arms × 3 runs = 6 runs; 2 MPI ranks × 1 thread"), std::string::npos) << r.err;
  const auto without_wall = [](const std::filesystem::path& d) {
    std::string s = slurp(d / "runs.csv");
    return std::regex_replace(s, std::regex(",[0-9.e+-]+\n"), "\n");  // wall_seconds is the last column
  };
  EXPECT_EQ(without_wall(one), without_wall(two));
  EXPECT_EQ(read_json_file(one / "statistics.json"), read_json_file(two / "statistics.json"));
  for (const char* run : {"sbb/run-000", "neat/run-002"}) expect_same_run(one / run, two / run);

  // Stopped by SIGTERM to rank 0 once a run is done, continued in one process.
  const auto three = dir / "three";
  neuroevo::test::BackgroundCli job({"study", study.string(), "--out", three.string()}, mpirun_prefix(2));
  ASSERT_TRUE(neuroevo::test::BackgroundCli::wait_until(
      [&] { return std::filesystem::exists(three / "runs.csv") && holder_pid(three) > 0; }));
  ASSERT_EQ(kill(holder_pid(three), SIGTERM), 0);
  EXPECT_EQ(job.wait(), 130);
  EXPECT_FALSE(std::filesystem::exists(three / "report.md"));
  r = run_cli({"study", study.string(), "--out", three.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("already done"), std::string::npos) << r.err;
  EXPECT_EQ(without_wall(one), without_wall(three));
}

TEST(Mpi, BadInputEndsEveryRankWithExitCodeTwo) {
  TempDir dir;
  auto r = run_cli_with(mpirun_prefix(2), {"run", (dir / "missing.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;
  const auto bad = dir.write("bad.yaml", std::string(kSbb) + "  host_gapp: 3\n");
  r = run_cli_with(mpirun_prefix(3), {"run", bad.string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("key 'host_gapp': unknown key"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  r = run_cli_with(mpirun_prefix(2), {"study", (dir / "nostudy.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
}
