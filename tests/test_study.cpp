// `neuroevo study` end to end: a tiny study (2 arms × 3 runs), interrupted by a real SIGINT and continued, must end
// with the runs.csv and statistics of the uninterrupted study; the generalization figures a run adds to its summary;
// bad study files are usage errors that name file, line and key and write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>

#include <fmt/format.h>

#include "neuroevo/host/study.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using neuroevo::test::read_json_file;
using neuroevo::test::run_cli;
using neuroevo::test::slurp;
using neuroevo::test::TempDir;

namespace {

const char* kSbb = R"(experiment:
  name: tiny_sbb
task:
  name: acrobot_swingup
  max_steps: 120
  test_points: 40
algorithm:
  name: sbb
  generations: 20
  host_population: 20
  host_gap: 10
  point_population: 10
  point_gap: 2
)";

const char* kNeat = R"(experiment:
  name: tiny_neat
task:
  name: acrobot_swingup
  max_steps: 120
  test_points: 40
algorithm:
  name: neat
  generations: 15
  population: 20
  point_population: 10
  point_gap: 2
)";

const char* kStudy = R"(name: tiny
runs: 3
first_seed: 11
set:
  experiment.test_every: 5
arms:
  - {name: sbb, label: SBB, config: sbb.yaml}
  - name: neat
    label: NEAT
    config: neat.yaml
analysis:
  measures: [swing_up_steps, test_champion_solved, test_population_mean_solved]
  lower_is_better: [swing_up_steps]
  reference: 82
  paired: [[sbb, neat]]
  gains: [[[sbb, neat], [neat, sbb]]]
  paper:
    sbb: {generalization: 5.0}
)";

// A CSV file as written by the study: cells quoted (quotes doubled) where they hold a comma, a quote or a line break.
std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& file) {
  const std::string text = slurp(file);
  std::vector<std::vector<std::string>> rows(1);
  std::string cell;
  bool in_quotes = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_quotes && c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
      cell += '"';
      ++i;
    } else if (c == '"') {
      in_quotes = !in_quotes;
    } else if (!in_quotes && (c == ',' || c == '\n')) {
      rows.back().push_back(std::move(cell));
      cell.clear();
      if (c == '\n') rows.emplace_back();
    } else {
      cell += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

// runs.csv without the wall_seconds column (the only one that differs between identical runs).
std::vector<std::vector<std::string>> runs_without_wall(const std::filesystem::path& dir) {
  auto rows = read_csv(dir / "runs.csv");
  const auto& header = rows.front();
  const auto wall = std::find(header.begin(), header.end(), "wall_seconds") - header.begin();
  EXPECT_LT(static_cast<std::size_t>(wall), header.size());
  for (auto& r : rows) r.erase(r.begin() + wall);
  return rows;
}

std::string column(const std::vector<std::vector<std::string>>& rows, std::size_t row, const std::string& name) {
  const auto& h = rows.front();
  const auto i = static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  EXPECT_LT(i, h.size()) << name;
  return i < rows.at(row).size() ? rows[row][i] : std::string();
}

// Two levels from each one-level run of the same seed (`from`).
const char* kFromStudy = R"(name: from
runs: 2
first_seed: 4
arms:
  - {name: one, config: sbb.yaml}
  - {name: two, config: sbb.yaml, set: {algorithm.levels: 2}, from: one}
)";

struct Study {
  TempDir dir;
  std::filesystem::path file;
  Study() {
    dir.write("sbb.yaml", kSbb);
    dir.write("neat.yaml", kNeat);
    file = dir.write("study.yaml", kStudy);
  }
};

}  // namespace

TEST(Study, InterruptedAndContinuedEqualsUninterrupted) {
  Study s;
  const auto full = s.dir / "full";
  const auto whole = run_cli({"study", s.file.string(), "--out", full.string(), "--jobs", "2"});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.err.find("study tiny: 2 arms × 3 runs = 6 runs; 2 at once"), std::string::npos) << whole.err;
  EXPECT_NE(whole.err.find("study tiny: 6/6 runs done"), std::string::npos) << whole.err;
  const auto rows = read_csv(full / "runs.csv");
  ASSERT_EQ(rows.size(), 7u);  // header and 6 runs: sbb 0-2, then neat 0-2, seeds 11-13
  EXPECT_EQ((std::vector<std::string>{rows[1][0], rows[1][1], rows[1][2]}),
            (std::vector<std::string>{"sbb", "0", "11"}));
  EXPECT_EQ((std::vector<std::string>{rows[6][0], rows[6][1], rows[6][2]}),
            (std::vector<std::string>{"neat", "2", "13"}));
  // Each row is its run's summary.json.
  const auto summary = read_json_file(full / "neat" / "run-001" / "summary.json");
  EXPECT_EQ(column(rows, 5, "evaluations"), std::to_string(summary.at("evaluations").get<long>()));
  EXPECT_EQ(column(rows, 5, "test_population_size"), "20");
  EXPECT_EQ(column(rows, 2, "test_population_size"), "10");  // SBB keeps H_size - H_gap hosts

  // The study's outputs.
  for (const char* f : {"study.yaml", "study.json", "report.md", "statistics.json", "figures/swing_up_steps.png",
                        "figures/swing_up_steps.svg", "figures/generalization.png", "figures/learning_curves.svg",
                        "figures/test_start_rate.png", "figures/best_policy_sbb.svg", "figures/best_policy_neat.png",
                        "logs/neat-run-002.log"})
    EXPECT_TRUE(std::filesystem::exists(full / f)) << f;
  const auto stats = read_json_file(full / "statistics.json");
  EXPECT_EQ(stats.at("arms").at("sbb").at("runs"), 3);
  EXPECT_EQ(stats.at("measures").at("test_champion_solved").at("per_arm").at("neat").at("n"), 3);
  EXPECT_EQ(stats.at("measures").at("test_champion_solved").at("pairwise").size(), 1u);
  // The paper's Fig. 6 statistic: per counted test start, the share of the final populations solving it. Its mean
  // over the starts is the per-run population mean reading's mean over the runs (every run counts the same starts).
  const auto& per_start = stats.at("per_test_start").at("population");
  EXPECT_EQ(per_start.at("starts"), std::stoi(column(rows, 1, "test_counted")));
  for (const char* arm : {"sbb", "neat"})
    EXPECT_NEAR(per_start.at("per_arm").at(arm).at("mean").get<double>(),
                stats.at("measures").at("test_population_mean_solved").at("per_arm").at(arm).at("mean").get<double>(),
                1e-9)
        << arm;
  // Seed by seed (analysis.paired): NEAT against SBB on the three seeds, as runs.csv has them.
  const auto& paired = stats.at("paired");
  ASSERT_EQ(paired.size(), 3u);  // one entry per measure
  EXPECT_EQ(paired[1].at("measure"), "test_champion_solved");
  int higher = 0, lower = 0, equal = 0;
  for (std::size_t k = 1; k <= 3; ++k) {
    const int sbb = std::stoi(column(rows, k, "test_champion_solved"));
    const int neat = std::stoi(column(rows, k + 3, "test_champion_solved"));
    ASSERT_EQ(column(rows, k, "seed"), column(rows, k + 3, "seed"));
    higher += neat > sbb ? 1 : 0;
    lower += neat < sbb ? 1 : 0;
    equal += neat == sbb ? 1 : 0;
  }
  EXPECT_EQ(paired[1].at("n"), 3);
  EXPECT_EQ((std::vector<int>{paired[1].at("higher"), paired[1].at("lower"), paired[1].at("equal")}),
            (std::vector<int>{higher, lower, equal}));
  // Gains compared (analysis.gains): NEAT over SBB against SBB over NEAT, seed by seed. The second gain is the first
  // negated, so the second is the larger exactly where SBB beat NEAT, and the quotient of the ratios is 1 / ratio².
  const auto& gains = stats.at("gains");
  ASSERT_EQ(gains.size(), 3u);  // one entry per measure
  EXPECT_EQ(gains[1].at("measure"), "test_champion_solved");
  EXPECT_EQ(gains[1].at("n"), 3);
  EXPECT_EQ((std::vector<int>{gains[1].at("higher"), gains[1].at("lower"), gains[1].at("equal")}),
            (std::vector<int>{lower, higher, equal}));
  EXPECT_NEAR(gains[1].at("gain_second").get<double>(), -gains[1].at("gain_first").get<double>(), 1e-12);
  EXPECT_NEAR(gains[1].at("gain_first").get<double>(), paired[1].at("mean_difference").get<double>(), 1e-12);
  if (!paired[1].at("ratio").is_null()) {
    const double ratio = paired[1].at("ratio").get<double>();
    EXPECT_NEAR(gains[1].at("ratio_of_ratios").get<double>(), 1.0 / (ratio * ratio), 1e-9);
  }
  const auto report = slurp(full / "report.md");
  EXPECT_NE(report.find("## Gains compared"), std::string::npos);
  EXPECT_NE(report.find("## Generalization, three readings"), std::string::npos);
  EXPECT_NE(report.find("## Against the paper"), std::string::npos);
  EXPECT_NE(report.find("## Per test start: the mean share of the final populations solving it (%)"),
            std::string::npos);

  // The same study, stopped by a real SIGINT once its first run is done, then continued.
  const auto part = s.dir / "part";
  neuroevo::test::BackgroundCli study({"study", s.file.string(), "--out", part.string(), "--jobs", "2"});
  ASSERT_TRUE(neuroevo::test::BackgroundCli::wait_until([&] { return std::filesystem::exists(part / "runs.csv"); }));
  study.signal(SIGINT);
  EXPECT_EQ(study.wait(), 130);  // four runs had not started: the study stops before them
  const auto stopped = read_csv(part / "runs.csv");
  EXPECT_GE(stopped.size(), 2u);
  EXPECT_LT(stopped.size(), 7u);
  EXPECT_FALSE(std::filesystem::exists(part / "report.md"));

  const auto resumed = run_cli({"study", s.file.string(), "--out", part.string(), "--jobs", "2"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("already done"), std::string::npos) << resumed.err;
  EXPECT_EQ(runs_without_wall(part), runs_without_wall(full));
  EXPECT_EQ(read_json_file(part / "statistics.json"), stats);
  const auto part_report = slurp(part / "report.md");

  // A finished study run again repeats nothing; --analyze redraws the report from the folder alone.
  const auto again = run_cli({"study", s.file.string(), "--out", part.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("(6 already done)"), std::string::npos) << again.err;
  std::filesystem::remove_all(part / "figures");
  std::filesystem::remove(part / "report.md");
  std::filesystem::remove(part / "statistics.json");
  const auto redrawn = run_cli({"study", "--analyze", part.string()});
  ASSERT_EQ(redrawn.exit_code, 0) << redrawn.err;
  EXPECT_EQ(read_json_file(part / "statistics.json"), stats);
  EXPECT_TRUE(std::filesystem::exists(part / "figures" / "generalization.svg"));
  EXPECT_EQ(slurp(part / "report.md"), part_report);
}

TEST(Study, ARunJudgesItsChampionAndItsPopulationOnTheTestSet) {
  TempDir dir;
  const auto cfg = dir.write("sbb.yaml", kSbb);
  const auto out = dir / "out";
  const auto r = run_cli({"run", cfg.string(), "--out", out.string(), "--quiet", "--seed", "3", "--set",
                          "experiment.test_every=5", "--set", "task.p_pf=0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = read_json_file(out / "summary.json");
  // The champion on each test start (champion_test.csv, written by the runner from its judging): the Acrobot counts
  // the starts that are not already in the capture region (|θ1 − π/2| > 0.3).
  const auto starts = read_csv(out / "champion_test.csv");
  ASSERT_EQ(starts[0], (std::vector<std::string>{"theta1", "counts", "solved", "steps", "fitness"}));
  int counted_starts = 0, counted_solved = 0, all_solved = 0;
  for (std::size_t k = 1; k < starts.size(); ++k) {
    const bool counts = starts[k][1] == "1", solved = starts[k][2] == "1";
    EXPECT_EQ(counts, std::abs(std::stod(starts[k][0]) - 1.5707963267948966) > 0.3) << starts[k][0];
    counted_starts += counts ? 1 : 0;
    counted_solved += counts && solved ? 1 : 0;
    all_solved += solved ? 1 : 0;
  }
  EXPECT_EQ(starts.size(), 1 + s.at("test_count").get<std::size_t>());
  EXPECT_EQ(counted_starts, s.at("test_counted").get<int>());
  EXPECT_EQ(counted_solved, s.at("test_champion_solved").get<int>());
  EXPECT_EQ(all_solved, s.at("test_solved").get<int>());
  EXPECT_EQ(s.at("test_population_size"), 10);
  const double mean = s.at("test_population_mean_solved").get<double>();
  const int union_solved = s.at("test_population_union_solved").get<int>();
  // Per test start, how many hosts solve it: the counted ones add up to the mean times the population.
  const auto table = read_csv(out / "population_test.csv");
  ASSERT_EQ(table.size(), 41u);
  ASSERT_EQ(table[0], (std::vector<std::string>{"point", "counts", "solved_by"}));
  int total = 0, any = 0, counted = 0;
  for (std::size_t k = 1; k < table.size(); ++k) {
    const int counts = std::stoi(table[k][1]), by = std::stoi(table[k][2]);
    EXPECT_LE(by, 10);
    counted += counts;
    total += counts * by;
    any += (counts != 0 && by > 0) ? 1 : 0;
  }
  EXPECT_EQ(counted, s.at("test_counted").get<int>());
  EXPECT_DOUBLE_EQ(mean, total / 10.0);
  EXPECT_EQ(union_solved, any);
  EXPECT_LE(mean, union_solved);
  // The champion's count every 5 generations; the last one is the final champion's.
  const auto log = read_csv(out / "generations.csv");
  ASSERT_EQ(log.size(), 21u);
  EXPECT_EQ(column(log, 1, "champion_test_solved"), "");
  EXPECT_NE(column(log, 5, "champion_test_solved"), "");
  EXPECT_EQ(column(log, 20, "champion_test_solved"), std::to_string(s.at("test_champion_solved").get<int>()));
  // A task without a test set cannot log one.
  const auto xor_cfg = dir.write(
      "xor.yaml",
      "task:\n  name: xor\nalgorithm:\n  name: neat\n  generations: 2\n  point_population: 1\n  point_gap: 0\n");
  const auto bad =
      run_cli({"run", xor_cfg.string(), "--out", (dir / "x").string(), "--set", "experiment.test_every=1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("experiment.test_every: task 'xor' has no test set"), std::string::npos) << bad.err;
}

TEST(Study, AnArmFromAnotherArmContinuesItsRunsWithTheResultsOfRunsFromTheStart) {
  // Two levels from each one-level run of the same seed (`from`), against the same two-level arm run from the start:
  // the same runs.csv (wall times aside); each continued run's log begins with the source's rows, wall times and all
  // (copied, not recomputed).
  Study s;
  const auto from_file = s.dir.write("from.yaml", kFromStudy);
  const auto plain_file = s.dir.write("plain.yaml", R"(name: plain
runs: 2
first_seed: 4
arms:
  - {name: one, config: sbb.yaml}
  - {name: two, config: sbb.yaml, set: {algorithm.levels: 2}}
)");
  const auto from = s.dir / "from", plain = s.dir / "plain";
  auto r = run_cli({"study", from_file.string(), "--out", from.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli({"study", plain_file.string(), "--out", plain.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(runs_without_wall(from), runs_without_wall(plain));
  const auto rows = runs_without_wall(from);
  ASSERT_EQ(rows.size(), 5U);
  for (int i = 0; i < 2; ++i) {
    const auto run = fmt::format("run-{:03}", i);
    const auto source = slurp(from / "one" / run / "generations.csv");
    const auto continued = slurp(from / "two" / run / "generations.csv");
    EXPECT_EQ(continued.substr(0, source.size()), source);
    EXPECT_GT(continued.size(), source.size());
    EXPECT_EQ(slurp(from / "two" / run / "champion.json"), slurp(plain / "two" / run / "champion.json"));
    EXPECT_EQ(read_json_file(from / "two" / run / "summary.json").at("generations"), 40);
  }
}

TEST(Study, RunsWhoseFoldersAreGoneCountByTheirRowsOfRunsCsv) {
  // runs.csv is the study's record: with run folders gone (a study carried to another machine with only its
  // runs.csv), their rows count as finished runs and stay as they were; a run still to make that starts `from` a
  // run known only by its row has that source run again, to the same result; a row of another experiment, one the
  // plan does not take, or a runs.csv that is not one, is a usage error.
  Study s;
  const auto file = s.dir.write("from.yaml", kFromStudy);
  const auto out = s.dir / "out";
  auto r = run_cli({"study", file.string(), "--out", out.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto full = read_csv(out / "runs.csv");
  ASSERT_EQ(full.size(), 5U);
  const std::string runs_csv = slurp(out / "runs.csv");
  const std::string identity = column(full, 1, "identity");
  EXPECT_EQ(nlohmann::json::parse(identity).at("algorithm_params").at("levels"), 1);
  const auto lines = [](const std::string& text) {  // no cell of this study holds a line break
    std::vector<std::string> found;
    std::size_t at = 0;
    for (std::size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
      found.push_back(text.substr(at, end + 1 - at));
    return found;
  };

  // Every folder gone: the study has nothing to do, and runs.csv is written back byte for byte.
  for (const char* arm : {"one", "two"}) std::filesystem::remove_all(out / arm);
  r = run_cli({"study", file.string(), "--out", out.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(4 already done)"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "runs.csv"), runs_csv);
  EXPECT_FALSE(std::filesystem::exists(out / "one"));
  // The same record saved with CRLF line breaks (RFC 4180, as a spreadsheet saves it): the same rows, written back as
  // the study writes them.
  std::string crlf;
  for (const auto& line : lines(runs_csv)) crlf += line.substr(0, line.size() - 1) + "\r\n";
  s.dir.write("out/runs.csv", crlf);
  r = run_cli({"study", file.string(), "--out", out.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(4 already done)"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "runs.csv"), runs_csv);

  // Run 1 of arm two lost its row too: it is run again, and so is its source, known only by its row.
  std::string kept;
  for (const auto& line : lines(runs_csv))
    if (!line.starts_with("two,1,")) kept += line;
  ASSERT_EQ(kept.size() + lines(runs_csv)[4].size(), runs_csv.size());
  s.dir.write("out/runs.csv", kept);
  r = run_cli({"study", file.string(), "--out", out.string(), "--jobs", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(2 already done)"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "one" / "run-001" / "checkpoint.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "two" / "run-001" / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "one" / "run-000"));
  EXPECT_EQ(runs_without_wall(out), [&] {
    auto all = full;
    const auto wall = std::find(all[0].begin(), all[0].end(), "wall_seconds") - all[0].begin();
    for (auto& row : all) row.erase(row.begin() + wall);
    return all;
  }());

  // A record is never dropped: a row of another experiment (the first arm now with other generations) whose folder
  // is gone, or a row the plan does not take (fewer runs), is a usage error that leaves runs.csv as it was.
  for (const char* arm : {"one", "two"}) std::filesystem::remove_all(out / arm);
  const std::string kept_csv = slurp(out / "runs.csv");
  const auto other = s.dir.write("other.yaml", R"(name: from
runs: 2
first_seed: 4
arms:
  - {name: one, config: sbb.yaml, set: {algorithm.generations: 21}}
  - {name: two, config: sbb.yaml, set: {algorithm.levels: 2}}
)");
  r = run_cli({"study", other.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the row of one/run-000 was made by another experiment than arm 'one'"), std::string::npos)
      << r.err;
  r = run_cli({"study", file.string(), "--out", out.string(), "--runs", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("its row of one/run-001 (seed 5) is not a run of this study as planned (1 runs per arm"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(slurp(out / "runs.csv"), kept_csv);
  // The same study without the first arm's changed generations takes every row: all four runs are done.
  auto plan = neuroevo::plan_study(neuroevo::load_study(file), out, std::nullopt, neuroevo::test::registry());
  ASSERT_EQ(plan.runs.size(), 4U);
  for (const auto& run : plan.runs) EXPECT_EQ(run.state, neuroevo::StudyRun::State::Done) << run.arm << run.index;

  // A runs.csv that is not one: a usage error naming the file and line, and nothing written.
  s.dir.write("out/runs.csv", lines(runs_csv)[0] + "one,0,4,\"open\nline\n");
  r = run_cli({"study", file.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((out / "runs.csv").string() + ":2: a quoted cell that does not end"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "one"));
}

TEST(Study, BadStudyFilesAreUsageErrorsThatWriteNothing) {
  Study s;
  const auto out = s.dir / "out";
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases{
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml, seeds: 3}\n", ":3: arms[0].seeds: unknown key"},
      {"runs: 2\narms:\n  - name: a\n    config: missing.yaml\n", ":4: arms[0].config: no such config file"},
      {"runs: 0\narms:\n  - {name: a, config: sbb.yaml}\n", ":1: runs: value 0 is out of range [1, 100000]"},
      {"runs: 2\narm:\n  - {name: a, config: sbb.yaml}\n", ":2: arm: unknown key"},
      {"runs: 2\narms:\n  - {name: a/b, config: sbb.yaml}\n", ":3: arms[0].name: 'a/b': use letters, digits"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\n  - {name: a, config: neat.yaml}\n",
       ":4: arms[1].name: 'a' names two arms"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml, set: {algorithm.generations: many}}\n",
       ":3: arm 'a': --set algorithm.generations=many: algorithm 'sbb' key 'generations': expected an integer"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  paper: {b: {success: 0.5}}\n",
       ":5: analysis.paper.b: not an arm of this study"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  measures: [swing_up_steps]\n  paper:\n"
       "    a: {swing_up_step: 80}\n",
       ":7: analysis.paper.a.swing_up_step: not a measure of this study (analysis.measures: [\"swing_up_steps\"])"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  paired: [[a, b]]\n",
       ":5: analysis.paired[0]: 'b' is not an arm of this study"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  paired: [[a, a]]\n",
       ":5: analysis.paired[0]: 'a' paired with itself"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  paired: [a]\n",
       ":5: analysis.paired[0]: expected two arm names"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\n  - {name: b, config: sbb.yaml}\nanalysis:\n"
       "  gains: [[[a, b], [b, c]]]\n",
       ":6: analysis.gains[0][1]: 'c' is not an arm of this study"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  gains: [[a, b]]\n",
       ":5: analysis.gains[0][0]: expected two arm names"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  gains: [[[a, b]]]\n",
       ":5: analysis.gains[0]: expected two arm pairs"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  settings: {x: [a, c]}\n"
       "  settings_measure: evaluations\n",
       ":5: analysis.settings.x: 'c' is not an arm of this study"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  settings: {x: [a]}\n",
       ":5: analysis.settings_measure: missing"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\nanalysis:\n  measures: [evaluations]\n"
       "  settings: {x: [a]}\n  settings_measure: episodes\n",
       ":7: analysis.settings_measure: 'episodes' is not a measure of this study"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml, from: b}\n  - {name: b, config: sbb.yaml}\n",
       ":3: arms[0].from: 'b' is not an arm listed before this one"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\n  - {name: b, config: neat.yaml, from: a}\n",
       ":4: arm 'b' from arm 'a': a run of algorithm 'neat' cannot start from this run of 'sbb'"},
      {"runs: 2\narms:\n  - {name: a, config: sbb.yaml}\n"
       "  - {name: b, config: sbb.yaml, from: a, set: {algorithm.levels: 2, task.max_steps: 100}}\n",
       ":4: arm 'b' from arm 'a': a run of algorithm 'sbb' cannot start from this run of 'sbb': task_params.max_steps "
       "differ"},
  };
  for (const auto& c : cases) {
    const auto file = s.dir.write("bad.yaml", c.text);
    const auto r = run_cli({"study", file.string(), "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_NE(r.err.find(file.string() + c.message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.text;
  }
  // A run folder made by another experiment is never taken for one of the study's.
  ASSERT_EQ(run_cli({"run", (s.dir / "sbb.yaml").string(), "--out", (out / "sbb" / "run-000").string(), "--quiet",
                     "--set", "algorithm.generations=2"})
                .exit_code,
            0);
  const auto clash = run_cli({"study", s.file.string(), "--out", out.string()});
  EXPECT_EQ(clash.exit_code, 2);
  EXPECT_NE(clash.err.find("run-000: this run folder was made by another experiment than arm 'sbb'"), std::string::npos)
      << clash.err;
  EXPECT_FALSE(std::filesystem::exists(out / "runs.csv"));
  // --analyze needs a study folder.
  const auto none = run_cli({"study", "--analyze", (s.dir / "nowhere").string()});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("nowhere: not a study folder"), std::string::npos) << none.err;
}

TEST(Study, EveryShippedStudyFilePlans) {
  // Each study under configs/ loads and plans (every arm's experiment resolved and built, every `from` checked to
  // be continued by its arm) without running anything.
  int studies = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(neuroevo::test::source_path("configs"))) {
    const auto name = e.path().filename().string();
    if (!e.is_regular_file() || !name.starts_with("study_") || e.path().extension() != ".yaml") continue;
    TempDir dir;
    SCOPED_TRACE(e.path().string());
    const auto plan = neuroevo::plan_study(neuroevo::load_study(e.path()), dir / "out", 2, neuroevo::test::registry());
    EXPECT_EQ(plan.runs.size(), 2 * plan.spec.arms.size());
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "planning writes nothing";
    ++studies;
  }
  EXPECT_GE(studies, 10);
}
