// The command-line contract (docs/design.md §2): list, describe, evaluate, and exit code 2 with a clear message for bad
// usage.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>

#include "neuroevo/trajectory.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using neuroevo::test::read_json_file;
using neuroevo::test::run_cli;
using neuroevo::test::TempDir;

TEST(Cli, ListShowsEveryAlgorithmAndTaskWithASummary) {
  const auto r = run_cli({"list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"random_search", "acrobot_handstand", "acrobot_swingup", "acrobot_generalization"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  EXPECT_NE(r.out.find("algorithm  random_search"), std::string::npos);
  EXPECT_NE(r.out.find("task       acrobot_swingup"), std::string::npos);
}

TEST(Cli, DescribeListsKeyTypeDefaultRangeAndDoc) {
  const auto r = run_cli({"describe", "acrobot_generalization"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("key"), std::string::npos);
  // p_pf defaults to 0 for the generalization variant (docs/design.md §3)
  EXPECT_NE(r.out.find("p_pf                 double  0            [0, 1]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("velocity_rule        choice  any          any|all"), std::string::npos) << r.out;
  const auto e = run_cli({"describe", "experiment"});
  EXPECT_EQ(e.exit_code, 0);
  EXPECT_NE(e.out.find("threads"), std::string::npos);
}

TEST(Cli, BadUsageExitsWithTwoAndAMessage) {
  auto r = run_cli({"describe", "nope"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'nope' is neither a registered algorithm nor a task"), std::string::npos) << r.err;
  r = run_cli({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"run"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("give a CONFIG.yaml"), std::string::npos) << r.err;
  r = run_cli({"run", "/nonexistent.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent.yaml: no such config file"), std::string::npos) << r.err;
  r = run_cli({"run", "x.yaml", "--threads", "-3"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"simulate", "--task", "acrobot_swingup", "--set", "lc=big", "--start", "4.7", "--actions", "-"}, "0\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set lc=big: task 'acrobot_swingup' key 'lc': expected a number, got 'big'"),
            std::string::npos)
      << r.err;
  r = run_cli({"simulate", "--task", "acrobat", "--start", "4.7", "--actions", "-"}, "0\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown task 'acrobat' (registered tasks: "), std::string::npos) << r.err;
  r = run_cli({"simulate", "--task", "xor", "--start", "0", "--actions", "-"}, "1\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("task 'xor' has no start points: leave out --start"), std::string::npos) << r.err;
  r = run_cli({"simulate", "--task", "double_pole", "--start", "0,0,0.07,0,0,0", "--actions", "-"}, "0.5\n1.5\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("<stdin>:2: value 1.5 of dimension 0 is outside [0, 1]"), std::string::npos) << r.err;
  r = run_cli({"simulate", "--task", "double_pole", "--start", "0,0,0.07,0,0,0", "--actions", "-"}, "0.5,0.5\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("<stdin>:1: 2 values, expected 1"), std::string::npos) << r.err;
  r = run_cli({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("simulate"), std::string::npos);
}

TEST(Cli, EvaluateRunsASavedPolicyOnTheTestSet) {
  TempDir dir;
  // An idle linear policy (always torque 0): it solves exactly the starts where doing nothing suffices.
  const auto file = dir.write("idle.json", R"({"kind":"linear","weights":[[0,0,0,0,0],[0,0,0,0,1],[0,0,0,0,0]]})");
  const auto r = run_cli({"evaluate", file.string(), "--task", "acrobot_generalization"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("test_points").size(), 200u);
  EXPECT_EQ(j.at("test_points")[0].at("start"), nlohmann::json::array({0.0}));
  EXPECT_EQ(j.at("test_points")[50].at("solved"), true);  // θ1 = π/2 exactly
  EXPECT_EQ(j.at("test_points")[50].at("steps"), 1);
  EXPECT_EQ(j.at("test_points")[150].at("solved"), false);  // hanging
  EXPECT_EQ(j.at("test_points")[150].at("steps"), 200);
  EXPECT_EQ(j.at("swing_up_steps"), nullptr);
  EXPECT_EQ(j.at("test_champion_solved"), 0);  // none of the 181 that count (only trivial starts are solved)
  EXPECT_EQ(j.at("test_counted"), 181);
  EXPECT_EQ(j.at("solved"), j.at("test_solved"));
  EXPECT_GE(j.at("solved").get<int>(), 1);
  EXPECT_LE(j.at("solved").get<int>(), 19);
}

TEST(Cli, EvaluateNamesThePolicyTreesDecidingHostsAndPrintsATrajectory) {
  // The golden quick two-level swing-up's champion: 81 decisions from the hanging start (its summary.json).
  const auto tree = neuroevo::test::source_path("tests/data/golden/quick/acrobot_swingup_hsbb/champion.json").string();
  const auto hosts = read_json_file(tree).at("levels").at(0).size();
  auto r = run_cli({"evaluate", tree, "--task", "acrobot_swingup", "--set", "lc=0.5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("swing_up_steps"), 81);
  int counted = 0;
  for (const auto& t : j.at("test_points")) {
    counted += t.at("counts").get<bool>() ? 1 : 0;
    EXPECT_LT(t.at("level0_host").get<std::size_t>(), hosts);
    EXPECT_GE(t.at("level0_hosts").get<int>(), 1);
  }
  EXPECT_EQ(counted, j.at("test_counted").get<int>());

  r = run_cli({"evaluate", tree, "--task", "acrobot_swingup", "--set", "lc=0.5", "--trajectory", "4.71238898038469"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream csv(r.out);
  std::string header, line, last;
  std::getline(csv, header);
  EXPECT_TRUE(header.starts_with("step,theta1,")) << header;
  EXPECT_TRUE(header.ends_with(",in_capture_region,level0_host")) << header;
  int decisions = 0;
  while (std::getline(csv, line)) {
    ++decisions;
    last = line;
    EXPECT_LT(std::stoul(line.substr(line.rfind(',') + 1)), hosts) << line;
  }
  EXPECT_EQ(decisions, 81);
  EXPECT_TRUE(last.ends_with(",1," + last.substr(last.rfind(',') + 1))) << last;  // in the capture region at the end

  r = run_cli({"evaluate", tree, "--task", "xor", "--trajectory", "0"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli({"evaluate", tree, "--task", "acrobot_swingup", "--trajectory", "up"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'up'"), std::string::npos) << r.err;
}

TEST(Cli, EvaluateRejectsBadPolicyFiles) {
  TempDir dir;
  auto r = run_cli({"evaluate", (dir / "missing.json").string(), "--task", "acrobot_swingup"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.json: cannot open file"), std::string::npos) << r.err;
  const auto corrupt = dir.write("corrupt.json", "{\"kind\": \"linear\", ");
  r = run_cli({"evaluate", corrupt.string(), "--task", "acrobot_swingup"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("corrupt.json: corrupt champion policy"), std::string::npos) << r.err;
  const auto kind = dir.write("kind.json", R"({"kind":"quantum"})");
  r = run_cli({"evaluate", kind.string(), "--task", "acrobot_swingup"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown policy kind 'quantum'"), std::string::npos) << r.err;
  const auto shape = dir.write("shape.json", R"({"kind":"linear","weights":[[0,0],[0,1]]})");
  r = run_cli({"evaluate", shape.string(), "--task", "acrobot_swingup"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the policy takes 1 observations and has 2 actions"), std::string::npos) << r.err;
  const auto malformed = dir.write("malformed.json", R"({"kind":"linear","weights":"lots"})");
  r = run_cli({"evaluate", malformed.string(), "--task", "acrobot_swingup"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("policy of kind 'linear' is malformed"), std::string::npos) << r.err;
}

TEST(Cli, SimulatePlaysABoxTaskFromValuesPerLine) {
  // Double pole's push is a box [0, 1]: the CLI's trajectory is the library's with the same values.
  const std::vector<double> pushes{1.0, 1.0, 0.25, 0.0, 0.5};
  std::string file;
  for (const double p : pushes) file += fmt::format("{}\n", p);
  const auto r = run_cli({"simulate", "--task", "double_pole", "--start", "0,0,0.07,0,0,0", "--actions", "-"}, file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto task = neuroevo::test::make_task("double_pole", {});
  std::size_t next = 0;
  const auto table = neuroevo::trajectory(*task, neuroevo::Point{{0, 0, 0.07, 0, 0, 0}},
                                          [&](const neuroevo::EpisodeBatch&, neuroevo::ActionBatch& a) {
                                            if (next >= pushes.size()) return false;
                                            a.values(0, 0) = pushes[next++];
                                            return true;
                                          });
  std::ostringstream expected;
  neuroevo::write_csv(expected, table);
  EXPECT_EQ(r.out, expected.str());
  EXPECT_EQ(table.rows.size(), pushes.size());
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "step,x,dx,theta1,dtheta1,theta2,dtheta2");
}
