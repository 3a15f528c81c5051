// Run-time plug-ins: a task built as a separate shared library against the SDK, loaded with --plugin or from
// NEUROEVO_PLUGIN_PATH, and clear errors for every way loading can fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "neuroevo/errors.hpp"
#include "neuroevo/plugin.hpp"
#include "support/cli.hpp"

using namespace neuroevo;
using neuroevo::test::plugin_path;
using neuroevo::test::read_json_file;
using neuroevo::test::run_cli;
using neuroevo::test::TempDir;

namespace {

std::string load_error(const std::filesystem::path& file) {
  Registry registry;
  try {
    registry.load_plugin(file);
  } catch (const UsageError& e) {
    EXPECT_TRUE(registry.tasks().empty());  // a failed load adds nothing
    EXPECT_TRUE(registry.plugin_files().empty());
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Plugin, LoadsATaskIntoTheRegistryThatOwnsIt) {
  Registry registry;
  registry.load_plugin(plugin_path("line_walk"));
  const auto& e = registry.task("line_walk");
  // The registry records which file each registration came from, and which files it holds.
  EXPECT_EQ(e.origin, std::filesystem::canonical(plugin_path("line_walk")).string());
  ASSERT_EQ(registry.plugin_files().size(), 1u);
  EXPECT_EQ(registry.plugin_files()[0], std::filesystem::canonical(plugin_path("line_walk")));
  const auto task = e.create(e.schema.defaults());
  EXPECT_EQ(task->action_space(), ActionSpace::discrete({-1.0, 0.0, 1.0}));
  const std::vector<Point> pts{{{1.0}}};
  auto batch = task->start(pts);
  ActionBatch left(task->action_space(), 1);
  left.index[0] = 0;
  batch->step(left);
  batch->step(left);
  EXPECT_TRUE(batch->outcome(0).solved);  // 1.0 − 0.5 − 0.5 = 0
  EXPECT_EQ(batch->outcome(0).steps, 2);
  // Loading the same file again is harmless; another registry is independent of this one.
  EXPECT_NO_THROW(registry.load_plugin(plugin_path("line_walk")));
  EXPECT_EQ(registry.plugin_files().size(), 1u);
  Registry other;
  EXPECT_THROW(other.task("line_walk"), UsageError);
}

TEST(Plugin, AClashWithARegisteredNameAddsNothing) {
  Registry registry;
  {
    Registrar mine = registry.registrar("test");
    SettingsSchema<int> none;
    mine.add_task("line_walk", "a task of the same name", none, [](int) -> std::unique_ptr<Task> { return nullptr; });
  }
  try {
    registry.load_plugin(plugin_path("line_walk"));
    ADD_FAILURE() << "loaded a plug-in whose task name is taken";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("task 'line_walk' is already registered (by test)"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(registry.task("line_walk").origin, "test");
  EXPECT_TRUE(registry.plugin_files().empty());
}

TEST(Plugin, LoadFailuresAreClearUsageErrors) {
  EXPECT_EQ(load_error("/nonexistent/lib.so"), "plug-in /nonexistent/lib.so: no such file");
  EXPECT_NE(load_error(plugin_path("not_a_plugin")).find("not a neuroevo plug-in (no NEUROEVO_PLUGIN entry point)"),
            std::string::npos);
  EXPECT_NE(
      load_error(plugin_path("bad_abi_plugin"))
          .find("built for plug-in ABI 999, this neuroevo has ABI " + std::to_string(NEUROEVO_PLUGIN_ABI_VERSION)),
      std::string::npos);
  TempDir dir;
  const auto junk = dir.write("junk.so", "this is not an ELF file");
  EXPECT_NE(load_error(junk).find("cannot be loaded"), std::string::npos);
}

TEST(Plugin, AnExperimentRunsWithAPluginTask) {
  TempDir dir;
  const auto cfg = dir.write("line.yaml",
                             "experiment:\n  name: line\n  seed: 2\ntask:\n  name: line_walk\n  max_steps: 20\n"
                             "algorithm:\n  name: random_search\n  generations: 10\n  samples: 5\n  points: 8\n");
  const auto out = dir / "out";
  auto r =
      run_cli({"run", cfg.string(), "--plugin", plugin_path("line_walk").string(), "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = read_json_file(out / "summary.json");
  EXPECT_EQ(s.at("task"), "line_walk");
  EXPECT_EQ(s.at("evaluations"), 10 * 5 * 8);
  // A linear policy easily learns to walk towards the origin from x = 3 (the task's success point).
  EXPECT_EQ(s.at("solved"), true);
  EXPECT_TRUE(s.at("evaluations_to_solve").is_number());
  // The runner's test-set table names the values of a task that names none v0, v1, …: line_walk's four starts.
  const std::string table = neuroevo::test::slurp(out / "champion_test.csv");
  EXPECT_EQ(table.substr(0, table.find('\n')), "v0,counts,solved,steps,fitness");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 5);
  EXPECT_EQ(s.at("test_count"), 4);

  // The same through the search path, and `list` shows where it came from.
  r = run_cli({"list"}, "",
              {"NEUROEVO_PLUGIN_PATH=" + plugin_path("line_walk").parent_path().string() +
               "/nothing-here:" + dir.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("line_walk"), std::string::npos);  // this dir holds no plug-in
  TempDir only;
  std::filesystem::copy_file(plugin_path("line_walk"), only / "line_walk.so");
  r = run_cli({"list"}, "", {"NEUROEVO_PLUGIN_PATH=" + only.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("line_walk"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[plug-in "), std::string::npos) << r.out;
  r = run_cli({"describe", "line_walk"}, "", {"NEUROEVO_PLUGIN_PATH=" + only.path().string()});
  EXPECT_NE(r.out.find("tolerance"), std::string::npos) << r.out;

  // Without the plug-in the task is unknown: exit 2, and no output folder.
  r = run_cli({"run", cfg.string(), "--out", (dir / "none").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown task 'line_walk'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "none"));
  // A bad plug-in on the command line: exit 2 with the reason.
  r = run_cli({"list", "--plugin", plugin_path("bad_abi_plugin").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("built for plug-in ABI 999"), std::string::npos) << r.err;
}
