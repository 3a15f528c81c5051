#include <gtest/gtest.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/host/config.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/registry.hpp"
#include "support/cli.hpp"
#include "support/registry.hpp"

using namespace neuroevo;
using neuroevo::test::TempDir;

namespace {

ParamSchema small_schema() {
  ParamSchema s;
  s.add_int("n", 3, 1, 10, "count").add_double("x", 0.5, 0.0, 1.0, "fraction").add_bool("flag", false, "switch");
  s.add_choice("mode", "any", {"any", "all"}, "rule").add_string("label", "none", "text");
  return s;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ParamSchema, DefaultsAreFilledAndRecorded) {
  const Params p = small_schema().resolve({{"n", {"7", "f.yaml:2"}}}, "test");
  EXPECT_EQ(p.get_int("n"), 7);
  EXPECT_FALSE(p.is_default("n"));
  EXPECT_DOUBLE_EQ(p.get_double("x"), 0.5);
  EXPECT_TRUE(p.is_default("x"));
  EXPECT_EQ(p.get_string("mode"), "any");
  EXPECT_FALSE(p.get_bool("flag"));
}

TEST(ParamSchema, ConvertsTypes) {
  const Params p = small_schema().resolve(
      {{"x", {"1e-1", "w"}}, {"flag", {"true", "w"}}, {"mode", {"all", "w"}}, {"label", {"abc", "w"}}}, "test");
  EXPECT_DOUBLE_EQ(p.get_double("x"), 0.1);
  EXPECT_TRUE(p.get_bool("flag"));
  EXPECT_EQ(p.get_string("mode"), "all");
  EXPECT_EQ(p.get_string("label"), "abc");
}

TEST(ParamSchema, ErrorsNameWhereKeyAndExpectation) {
  const auto s = small_schema();
  EXPECT_EQ(error_of([&] {
              s.resolve({{"nn", {"1", "cfg.yaml:4"}}}, "task 't'");
            }),
            "cfg.yaml:4: task 't' key 'nn': unknown key (known keys: n, x, flag, mode, label)");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"n", {"2.5", "cfg.yaml:5"}}}, "task 't'");
            }),
            "cfg.yaml:5: task 't' key 'n': expected an integer, got '2.5'");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"n", {"11", "cfg.yaml:5"}}}, "task 't'");
            }),
            "cfg.yaml:5: task 't' key 'n': value 11 is out of range [1, 10]");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"x", {"abc", "--set task.x=abc"}}}, "task 't'");
            }),
            "--set task.x=abc: task 't' key 'x': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"x", {"-0.1", "w"}}}, "o");
            }),
            "w: o key 'x': value -0.1 is out of range [0, 1]");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"flag", {"maybe", "w"}}}, "o");
            }),
            "w: o key 'flag': expected true or false, got 'maybe'");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"mode", {"some", "w"}}}, "o");
            }),
            "w: o key 'mode': expected one of any|all, got 'some'");
  EXPECT_EQ(error_of([&] { s.resolve({{"x", {"nan", "w"}}}, "o"); }), "w: o key 'x': expected a number, got 'nan'");
}

TEST(ParamSchema, AMapKeyTakesAYamlMapAndNoOtherKeyDoes) {
  ParamSchema s;
  s.add_map("kwargs", "keyword arguments").add_string("label", "none", "text");
  EXPECT_EQ(s.defaults().get_string("kwargs"), "{}");
  EXPECT_EQ(s.resolve({{"kwargs", {"{a: 1, b: [2, 3]}", "w", true}}}, "o").get_string("kwargs"), "{a: 1, b: [2, 3]}");
  // From the command line a map comes as flow text, a scalar.
  EXPECT_EQ(s.resolve({{"kwargs", {"{g: 9.81}", "--set task.kwargs={g: 9.81}"}}}, "o").get_string("kwargs"),
            "{g: 9.81}");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"kwargs", {"3", "w"}}}, "o");
            }),
            "w: o key 'kwargs': expected a map of key: value, got '3'");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"kwargs", {"[1, 2]", "w", true}}}, "o");
            }),
            "w: o key 'kwargs': expected a map of key: value, got '[1, 2]'");
  EXPECT_EQ(error_of([&] {
              s.resolve({{"label", {"{a: 1}", "w", true}}}, "o");
            }),
            "w: o key 'label': expected a single value, got '{a: 1}'");
}

TEST(Config, AMapInAFileArrivesAsItsFlowTextAndOnlyAMapKeyTakesIt) {
  TempDir dir;
  const auto file = dir.write("m.yaml",
                              "task:\n  name: acrobot_swingup\n  kwargs:\n    render_mode: rgb_array\n"
                              "    sizes: [1, 2]\nalgorithm:\n  name: random_search\n");
  const auto config = load_experiment_config(file);
  ASSERT_TRUE(config.task.contains("kwargs"));
  EXPECT_EQ(config.task.at("kwargs").text, "{render_mode: rgb_array, sizes: [1, 2]}");
  EXPECT_TRUE(config.task.at("kwargs").structured);
  const auto scalar_key = dir.write("s.yaml",
                                    "task:\n  name: acrobot_swingup\n  lc: {a: 1}\n"
                                    "algorithm:\n  name: random_search\n");
  EXPECT_EQ(error_of([&] { resolve_experiment(load_experiment_config(scalar_key), test::registry()); }),
            scalar_key.string() + ":3: task 'acrobot_swingup' key 'lc': expected a single value, got '{a: 1}'");
}

TEST(Config, ExtendsMergesAndOverridesWin) {
  TempDir dir;
  dir.write("base.yaml",
            "experiment:\n  name: base\n  seed: 5\ntask:\n  name: acrobot_swingup\n  lc: 1.0\n"
            "algorithm:\n  name: random_search\n  generations: 4\n");
  const auto child =
      dir.write("sub/child.yaml", "extends: ../base.yaml\nexperiment:\n  seed: 9\ntask:\n  p_pf: 0.25\n");
  auto config = load_experiment_config(child);
  apply_override(config, "algorithm.samples=3");
  const auto r = resolve_experiment(config, test::registry());
  EXPECT_EQ(r.experiment.get_string("name"), "base");
  EXPECT_EQ(r.experiment.get_int("seed"), 9);
  EXPECT_EQ(r.task_name, "acrobot_swingup");
  EXPECT_DOUBLE_EQ(r.task.get_double("lc"), 1.0);
  EXPECT_DOUBLE_EQ(r.task.get_double("p_pf"), 0.25);
  EXPECT_EQ(r.algorithm.get_int("generations"), 4);
  EXPECT_EQ(r.algorithm.get_int("samples"), 3);
}

TEST(Config, ResolvedYamlLoadsBackToTheSameExperiment) {
  TempDir dir;
  const auto file = dir.write("a.yaml",
                              "task:\n  name: acrobot_generalization\n  velocity_rule: all\n"
                              "algorithm:\n  name: random_search\n");
  const auto r1 = resolve_experiment(load_experiment_config(file), test::registry());
  const auto again = dir.write("resolved.yaml", to_yaml(r1));
  const auto r2 = resolve_experiment(load_experiment_config(again), test::registry());
  EXPECT_EQ(to_yaml(r1), to_yaml(r2));
  EXPECT_EQ(r2.task.get_string("velocity_rule"), "all");
  EXPECT_DOUBLE_EQ(r2.task.get_double("start_theta1"), r1.task.get_double("start_theta1"));
}

TEST(Config, BadFilesAreReportedWithFileAndLine) {
  TempDir dir;
  const auto bad_yaml = dir.write("bad.yaml", "task:\n  name: [unclosed\n");
  EXPECT_NE(error_of([&] { load_experiment_config(bad_yaml); }).find("bad.yaml:"), std::string::npos);

  const auto unknown_section = dir.write("sec.yaml", "task:\n  name: acrobot_swingup\nalgorithmz:\n  name: x\n");
  EXPECT_EQ(
      error_of([&] { load_experiment_config(unknown_section); }),
      unknown_section.string() + ":3: algorithmz: unknown section (expected experiment, task, algorithm or extends)");

  const auto unknown_key = dir.write("key.yaml",
                                     "task:\n  name: acrobot_swingup\n  lcc: 0.5\n"
                                     "algorithm:\n  name: random_search\n");
  EXPECT_EQ(error_of([&] {
              resolve_experiment(load_experiment_config(unknown_key), test::registry());
            }).rfind(unknown_key.string() + ":3: task 'acrobot_swingup' key 'lcc': unknown key", 0),
            0u);

  const auto unknown_task = dir.write("task.yaml", "task:\n  name: acrobat\nalgorithm:\n  name: random_search\n");
  EXPECT_EQ(error_of([&] {
              resolve_experiment(load_experiment_config(unknown_task), test::registry());
            }).rfind(unknown_task.string() + ":2: unknown task 'acrobat'", 0),
            0u);

  const auto cycle_a = dir.write("ca.yaml", "extends: cb.yaml\n");
  dir.write("cb.yaml", "extends: ca.yaml\n");
  EXPECT_NE(error_of([&] { load_experiment_config(cycle_a); }).find("cycle"), std::string::npos);
  EXPECT_NE(error_of([&] { load_experiment_config(dir / "missing.yaml"); }).find("no such config file"),
            std::string::npos);
}

TEST(Config, OverrideSyntaxIsChecked) {
  ExperimentConfig c;
  EXPECT_NE(error_of([&] { apply_override(c, "lc=1"); }).find("expected --set section.key=value"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(c, "tusk.lc=1"); }).find("unknown section"), std::string::npos);
  apply_override(c, "task.lc=1.5");
  EXPECT_EQ(c.task.at("lc").text, "1.5");
  EXPECT_EQ(c.task.at("lc").where, "--set task.lc=1.5");
}
