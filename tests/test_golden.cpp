// The shipped configs never change their results by accident: each quick config and each NEAT validation config
// gives the summary.json, champion.json and generations.csv (wall times aside) stored in tests/data/golden/. They
// were written by the binary of commit 8eee938 on this machine kind, except the four NEAT ones (neat/xor,
// neat/double_pole, quick/acrobot_*_neat), rewritten on purpose when NEAT was brought in line with 1.2.1 (new node
// ids, the crossover enable rule, the NEAT-paper task setup; docs/neat.md);
// champion.json is stored compact and compared as JSON values (every number read back exactly). summary.json may hold
// the fields added since, listed in kAddedFields (measurements of the result, never a change of it). In the sanitizer
// build (a quick run takes minutes there) each run stops after its first generations, which must equal the first rows
// of the stored generations.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "support/cli.hpp"

using namespace neuroevo::test;

namespace {

// Columns of generations.csv added after the stored outputs were written: the training points' spread (measurements
// of the run, never a change of it).
const std::vector<std::string> kAddedColumns{"points_distinct", "points_test_coverage", "points_theta1_sd"};

// generations.csv without its wall_seconds column and the columns added since.
std::vector<std::string> rows_without_wall(const std::filesystem::path& file) {
  std::istringstream in(slurp(file));
  std::string line;
  std::vector<std::string> rows;
  std::vector<std::uint8_t> dropped;
  bool wall = false;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (rows.empty()) {
      for (const auto& c : cells) {
        const bool added = std::find(kAddedColumns.begin(), kAddedColumns.end(), c) != kAddedColumns.end();
        wall = wall || c == "wall_seconds";
        dropped.push_back(c == "wall_seconds" || added ? 1 : 0);
      }
      EXPECT_TRUE(wall) << file;
    }
    std::string joined;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i >= dropped.size() || dropped[i] == 0) joined += cells[i] + ",";
    rows.push_back(joined);
  }
  return rows;
}

// Summary fields added after the stored outputs were written: the generalization figures (the test set read three
// ways), whether each frozen level holds its champion, and the test-set counts the runner now writes for every task.
const std::vector<std::string> kAddedFields{"test_counted",
                                            "test_champion_solved",
                                            "test_population_size",
                                            "test_population_mean_solved",
                                            "test_population_union_solved",
                                            "level_champions_frozen",
                                            "test_count",
                                            "test_solved"};
// Fields the stored outputs hold under an older name: the Acrobot's non-trivial starts are the test points that
// count, read by the runner for every task.
const std::vector<std::pair<std::string, std::string>> kRenamedFields{
    {"test_non_trivial", "test_counted"}, {"test_solved_non_trivial", "test_champion_solved"}};

// Every stored summary field has its value in `out` (under its new name), and `out` adds only kAddedFields.
void expect_stored_summary(const std::filesystem::path& out, const std::filesystem::path& golden) {
  const auto now = comparable_summary(out);
  const auto stored = comparable_summary(golden);
  std::set<std::string> seen;
  for (const auto& [key, value] : stored.items()) {
    std::string name = key;
    for (const auto& [old_name, new_name] : kRenamedFields)
      if (key == old_name) name = new_name;
    seen.insert(name);
    ASSERT_TRUE(now.contains(name)) << "summary.json lacks " << name;
    EXPECT_EQ(now.at(name), value) << "summary.json field " << name;
  }
  for (const auto& [key, value] : now.items()) {
    if (!seen.contains(key)) {
      EXPECT_NE(std::find(kAddedFields.begin(), kAddedFields.end(), key), kAddedFields.end())
          << "summary.json has a new field " << key;
    }
  }
}

class Golden : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(Golden, OutputsAreTheStoredOnes) {
  const std::string name = GetParam();
  const auto golden = source_path("tests/data/golden/" + name);
  TempDir dir;
  const auto out = dir / "out";
  std::vector<std::string> args{
      "run", source_path("configs/" + name + ".yaml").string(), "--out", out.string(), "--quiet", "--threads", "2"};
#ifdef NEUROEVO_SANITIZED
  constexpr std::size_t kGenerations = 2;  // initialization, evaluation and one round of breeding
  args.insert(args.end(), {"--stop-after", std::to_string(kGenerations)});
  const auto r = run_cli(args);
  ASSERT_TRUE(r.exit_code == 130 || r.exit_code == 0) << r.err;  // 0: the run ended (solved) within those generations
  const auto first = rows_without_wall(out / "generations.csv");
  const auto stored = rows_without_wall(golden / "generations.csv");
  ASSERT_LE(first.size(), stored.size());
  ASSERT_GE(first.size(), std::min(stored.size(), kGenerations + 1));
  for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], stored[i]) << "generations.csv row " << i;
  if (r.exit_code == 130) return;
#else
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
#endif
  expect_stored_summary(out, golden);
  EXPECT_TRUE(read_json_file(out / "champion.json") == read_json_file(golden / "champion.json"))
      << "champion.json differs from " << golden;
  const auto now = rows_without_wall(out / "generations.csv");
  const auto before = rows_without_wall(golden / "generations.csv");
  ASSERT_EQ(now.size(), before.size());
  for (std::size_t i = 0; i < now.size(); ++i) ASSERT_EQ(now[i], before[i]) << "generations.csv row " << i;
}

INSTANTIATE_TEST_SUITE_P(ShippedConfigs, Golden,
                         ::testing::Values("quick/acrobot_swingup_sbb", "quick/acrobot_swingup_hsbb",
                                           "quick/acrobot_swingup_neat", "quick/acrobot_swingup_random",
                                           "quick/acrobot_generalization_sbb", "quick/acrobot_generalization_neat",
                                           "neat/xor", "neat/double_pole"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (c == '/') c = '_';
                           return n;
                         });
