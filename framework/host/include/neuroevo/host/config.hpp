#pragma once
// YAML experiments (docs/design.md §2; host side, not part of the plug-in SDK). A file has the sections `experiment`,
// `task` and `algorithm` (each a map of scalar keys; `task.name` and `algorithm.name` pick the plug-ins) and may start
// from another file with `extends: path` (relative to the file; the extending file's keys win). `--set
// section.key=value` overrides one key. Every value remembers where it came from, so an error names the file, line and
// key.
//
// The framework adds one key to the task section of every task with a box action space: `action_levels: K` puts the
// task behind the discretization adapter (discretize.hpp), K levels per dimension, so a discrete-action algorithm
// (SBB) can run on it. Without the key the task keeps its own action space.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "neuroevo/host/islands.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/registry.hpp"
#include "neuroevo/settings.hpp"

namespace neuroevo {

struct ExperimentConfig {
  std::filesystem::path file;  // the file the user named
  GivenValues experiment;
  GivenValues task;       // includes "name"
  GivenValues algorithm;  // includes "name"
};

// Reads a config file and everything it extends. Throws UsageError/ConfigError.
ExperimentConfig load_experiment_config(const std::filesystem::path& file);
// Parses config text (no `extends`); `source` names it in messages.
ExperimentConfig parse_experiment_config(const std::string& text, const std::filesystem::path& source);
// Applies one `--set section.key=value` override; `default_section`, when given, is the section of a bare
// `key=value` (`neuroevo simulate --set lc=1.0` sets a task key).
void apply_override(ExperimentConfig& config, const std::string& assignment, const std::string& default_section = "");

// The `experiment` section.
struct ExperimentSettings {
  std::string name;
  std::uint64_t seed;
  int runs;
  int threads;
  std::string output;
  int checkpoint_every;
  int test_every;
  int points_every;
  int progress_every;
  int batch_width;
  IslandSettings islands;  // islands, island_champion, island_validation_points (islands.hpp)
};
const SettingsSchema<ExperimentSettings>& experiment_settings();
inline const ParamSchema& experiment_schema() {
  return experiment_settings().params();
}

// The framework's key of the task section (see the top of this file), and its schema (given only for a box task).
inline constexpr const char* kActionLevelsKey = "action_levels";
const ParamSchema& action_levels_schema();

struct ResolvedExperiment {
  Params experiment;
  std::string task_name;
  Params task;
  int action_levels = 0;  // 0: the task's own action space
  std::string algorithm_name;
  Params algorithm;

  ExperimentSettings settings() const { return experiment_settings().bind(experiment); }
};

// Validates every section against its schema (the plug-ins' schemas come from `registry`).
ResolvedExperiment resolve_experiment(const ExperimentConfig& config, const Registry& registry);
// Only the task section (commands that build a task alone).
ResolvedExperiment resolve_task(const ExperimentConfig& config, const Registry& registry);

// The task of a resolved experiment, behind the discretization adapter when action_levels is set.
std::unique_ptr<Task> make_task(const ResolvedExperiment& resolved, const Registry& registry);

// The algorithm of a resolved experiment: the algorithm plug-in's, or `experiment.islands` of them (islands.hpp).
std::unique_ptr<Algorithm> make_algorithm(const ResolvedExperiment& resolved, const Registry& registry);

// The fully resolved config as YAML (every key, defaults included); loading it again gives the same experiment.
std::string to_yaml(const ResolvedExperiment& resolved);

}  // namespace neuroevo
