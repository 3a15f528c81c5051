#pragma once
// YAML experiments (SPEC §2). A file has the sections `experiment`, `task` and `algorithm` (each a map of scalar
// keys; `task.name` and `algorithm.name` pick the plug-ins) and may start from another file with `extends: path`
// (relative to the file; the extending file's keys win). `--set section.key=value` overrides one key. Every value
// remembers where it came from, so an error names the file, line and key.
#include <filesystem>
#include <string>
#include <vector>

#include "neuroevo/params.hpp"
#include "neuroevo/registry.hpp"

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
// Applies one `--set section.key=value` override.
void apply_override(ExperimentConfig& config, const std::string& assignment);

// The schema of the `experiment` section.
const ParamSchema& experiment_schema();

struct ResolvedExperiment {
  Params experiment;
  std::string task_name;
  Params task;
  std::string algorithm_name;
  Params algorithm;
};

// Validates every section against its schema (the plug-ins' schemas come from `registry`).
ResolvedExperiment resolve_experiment(const ExperimentConfig& config, const Registry& registry);

// The fully resolved config as YAML (every key, defaults included); loading it again gives the same experiment.
std::string to_yaml(const ResolvedExperiment& resolved);

}  // namespace neuroevo
