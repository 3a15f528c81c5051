#include "neuroevo/host/config.hpp"

#include <set>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/host/discretize.hpp"
#include "neuroevo/host/io.hpp"

namespace neuroevo {
namespace {

std::string where(const std::filesystem::path& file, const YAML::Mark& mark) {
  return mark.line >= 0 ? fmt::format("{}:{}", file.string(), mark.line + 1) : file.string();
}

GivenValues* section_of(ExperimentConfig& c, std::string_view name) {
  if (name == "experiment") return &c.experiment;
  if (name == "task") return &c.task;
  if (name == "algorithm") return &c.algorithm;
  return nullptr;
}

void load_text(const std::string& text, const std::filesystem::path& file, ExperimentConfig& config,
               std::set<std::filesystem::path>* seen);

void load_into(const std::filesystem::path& file, ExperimentConfig& config, std::set<std::filesystem::path>& seen) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw UsageError(fmt::format("{}: no such config file", file.string()));
  const auto canonical = std::filesystem::canonical(file);
  if (!seen.insert(canonical).second)
    throw UsageError(fmt::format("{}: 'extends' forms a cycle through this file", file.string()));

  load_text(read_file(file), file, config, &seen);
}

// Reads the sections of one config text into `config`; `extends` is followed only when `seen` is given.
void load_text(const std::string& text, const std::filesystem::path& file, ExperimentConfig& config,
               std::set<std::filesystem::path>* seen) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw UsageError(fmt::format("{}: invalid YAML: {}", where(file, e.mark), e.msg));
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw UsageError(fmt::format("{}: a config must be a map of sections", where(file, root.Mark())));

  // The base comes first so that this file's keys override it.
  if (auto ext = root["extends"]) {
    if (!ext.IsScalar() || seen == nullptr)
      throw ConfigError(where(file, ext.Mark()), "extends", "expected the path of another config file");
    load_into(file.parent_path() / ext.as<std::string>(), config, *seen);
  }
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) throw ConfigError(where(file, kv.first.Mark()), "section", "expected a section name");
    const auto name = kv.first.as<std::string>();
    if (name == "extends") continue;
    GivenValues* section = section_of(config, name);
    if (section == nullptr)
      throw ConfigError(where(file, kv.first.Mark()), name,
                        "unknown section (expected experiment, task, algorithm or extends)");
    if (kv.second.IsNull()) continue;
    if (!kv.second.IsMap()) throw ConfigError(where(file, kv.second.Mark()), name, "expected a map of key: value");
    for (const auto& item : kv.second) {
      if (!item.first.IsScalar()) throw ConfigError(where(file, item.first.Mark()), name, "expected a key name");
      const auto key = item.first.as<std::string>();
      if (item.second.IsMap() || item.second.IsSequence()) {
        // Kept as flow text; only a map key accepts it (ParamSchema::resolve says so for any other).
        YAML::Emitter flow;
        flow.SetMapFormat(YAML::Flow);
        flow.SetSeqFormat(YAML::Flow);
        flow << item.second;
        (*section)[key] = GivenValue{flow.c_str(), where(file, item.first.Mark()), true};
        continue;
      }
      if (!item.second.IsScalar())
        throw ConfigError(where(file, item.second.Mark()), fmt::format("{}.{}", name, key), "expected a single value");
      (*section)[key] = GivenValue{item.second.Scalar(), where(file, item.first.Mark())};
    }
  }
}

SettingsSchema<ExperimentSettings> make_experiment_settings() {
  using E = ExperimentSettings;
  SettingsSchema<E> s;
  s.text("name", &E::name, "experiment", "Name of the experiment (used for the default output folder).")
      .integer("seed", &E::seed, 1, 0, std::int64_t{1} << 53,
               "Run seed: the result depends only on the config and this.")
      .integer("runs", &E::runs, 1, 1, 10000, "Independent runs; run i uses seed + i and writes into run-NNN/.")
      .integer("threads", &E::threads, 0, 0, 1024,
               "Worker threads for evaluation (0 = all cores). Never changes a result.")
      .text("output", &E::output, "", "Output folder (default results/<name>).")
      .integer("checkpoint_every", &E::checkpoint_every, 50, 1, 1000000,
               "Write a checkpoint every this many generations (and always at the end, on Ctrl-C and --stop-after).")
      .integer("test_every", &E::test_every, 0, 0, 1000000,
               "Every this many generations, judge the champion on the task's test set and log the count in "
               "generations.csv (champion_test_solved; 0 = never). Never used for selection.")
      .integer("points_every", &E::points_every, 0, 0, 1000000,
               "Every this many generations, append the training points to training_points.csv (generation, "
               "index in the population, values; 0 = never): the picture of the point population over a run.")
      .integer("progress_every", &E::progress_every, 10, 1, 1000000,
               "Without a terminal, print a progress line every this many generations.")
      .integer("batch_width", &E::batch_width, 64, 1, 4096,
               "Episodes advanced in lockstep per batch. Never changes a result.")
      .integer("islands", member(&E::islands, &IslandSettings::count), 1, 1, 64,
               "Independent populations of the algorithm run one after another in one run, each for the "
               "algorithm's full generations (so K islands cost K runs); the champion is named among theirs "
               "(island_champion). 1: the algorithm alone (the paper).")
      .choice("island_champion", member(&E::islands, &IslandSettings::champion), "fitness",
              std::vector<std::pair<std::string, IslandChampion>>{{"fitness", IslandChampion::Fitness},
                                                                  {"success_point", IslandChampion::SuccessPoint},
                                                                  {"validation", IslandChampion::Validation}},
              "islands > 1: how the run's champion is named among the island champions: fitness (each island's "
              "champion fitness), success_point (the best episode from the task's success point) or validation "
              "(the most validation starts solved; never the test set).")
      .integer("island_validation_points", member(&E::islands, &IslandSettings::validation_points), 100, 1, 100000,
               "island_champion: validation: starts of the task's initial routine each island champion plays "
               "(counted evaluations).");
  return s;
}

}  // namespace

const SettingsSchema<ExperimentSettings>& experiment_settings() {
  static const SettingsSchema<ExperimentSettings> settings = make_experiment_settings();
  return settings;
}

ExperimentConfig load_experiment_config(const std::filesystem::path& file) {
  ExperimentConfig config;
  config.file = file;
  std::set<std::filesystem::path> seen;
  load_into(file, config, seen);
  return config;
}

ExperimentConfig parse_experiment_config(const std::string& text, const std::filesystem::path& source) {
  ExperimentConfig config;
  config.file = source;
  load_text(text, source, config, nullptr);
  return config;
}

void apply_override(ExperimentConfig& config, const std::string& assignment, const std::string& default_section) {
  const std::string where = "--set " + assignment;
  const auto eq = assignment.find('=');
  auto dot = assignment.find('.');
  if (dot != std::string::npos && dot > eq) dot = std::string::npos;
  std::string section = default_section;
  if (dot != std::string::npos) section = assignment.substr(0, dot);
  const std::size_t key_begin = dot == std::string::npos ? 0 : dot + 1;
  if (eq == std::string::npos || section.empty() || key_begin >= eq)
    throw UsageError(fmt::format("{}: expected --set section.key=value (e.g. --set task.lc=1.0)", where));
  const std::string key = assignment.substr(key_begin, eq - key_begin);
  GivenValues* values = section_of(config, section);
  if (values == nullptr) throw ConfigError(where, section, "unknown section (expected experiment, task or algorithm)");
  (*values)[key] = GivenValue{assignment.substr(eq + 1), where};
}

namespace {

std::pair<std::string, GivenValues> split_name(const GivenValues& section, const std::string& what,
                                               const std::filesystem::path& file) {
  GivenValues rest = section;
  auto it = rest.find("name");
  if (it == rest.end())
    throw ConfigError(file.string(), what + ".name", fmt::format("missing: every config names its {}", what));
  std::string name = it->second.text;
  rest.erase(it);
  return {name, rest};
}

}  // namespace

const ParamSchema& action_levels_schema() {
  static const ParamSchema schema = [] {
    ParamSchema s;
    s.add_int(kActionLevelsKey, 0, 2, 64,
              "Framework: discretize each box dimension into this many levels (for SBB, random_search); unset = the "
              "task's own action space.");
    return s;
  }();
  return schema;
}

ResolvedExperiment resolve_task(const ExperimentConfig& config, const Registry& registry) {
  ResolvedExperiment r;
  auto [task_name, task_values] = split_name(config.task, "task", config.file);
  try {
    r.task_name = registry.task(task_name).name;
  } catch (const UsageError& e) {
    throw UsageError(fmt::format("{}: {}", config.task.at("name").where, e.what()));
  }
  const std::string owner = fmt::format("task '{}'", task_name);
  if (auto it = task_values.find(kActionLevelsKey); it != task_values.end()) {
    r.action_levels = action_levels_schema().resolve({*it}, owner).get_int32(kActionLevelsKey);
    task_values.erase(it);
  }
  r.task = registry.task(task_name).schema.resolve(task_values, owner);
  return r;
}

ResolvedExperiment resolve_experiment(const ExperimentConfig& config, const Registry& registry) {
  const Params experiment = experiment_schema().resolve(config.experiment, "experiment");
  auto [algo_name, algo_values] = split_name(config.algorithm, "algorithm", config.file);
  ResolvedExperiment r = resolve_task(config, registry);
  r.experiment = experiment;
  try {
    r.algorithm_name = registry.algorithm(algo_name).name;
  } catch (const UsageError& e) {
    throw UsageError(fmt::format("{}: {}", config.algorithm.at("name").where, e.what()));
  }
  r.algorithm = registry.algorithm(algo_name).schema.resolve(algo_values, fmt::format("algorithm '{}'", algo_name));
  return r;
}

std::unique_ptr<Task> make_task(const ResolvedExperiment& resolved, const Registry& registry) {
  auto task = registry.task(resolved.task_name).create(resolved.task);
  if (resolved.action_levels == 0) return task;
  return std::make_unique<DiscretizedTask>(std::move(task), resolved.action_levels);
}

std::unique_ptr<Algorithm> make_algorithm(const ResolvedExperiment& resolved, const Registry& registry) {
  const AlgorithmEntry& entry = registry.algorithm(resolved.algorithm_name);
  const IslandSettings islands = resolved.settings().islands;
  if (islands.count == 1) return entry.create(resolved.algorithm);
  return std::make_unique<Islands>(islands,
                                   [create = entry.create, params = resolved.algorithm] { return create(params); });
}

namespace {

void emit_params(YAML::Emitter& out, const Params& p) {
  for (const auto& [key, value] : p.values()) {
    out << YAML::Key << key << YAML::Value;
    if (std::holds_alternative<std::string>(value)) {
      out << YAML::DoubleQuoted << std::get<std::string>(value);
    } else {
      out << format_value(value);
    }
  }
}

}  // namespace

std::string to_yaml(const ResolvedExperiment& r) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "experiment" << YAML::Value << YAML::BeginMap;
  emit_params(out, r.experiment);
  out << YAML::EndMap;
  out << YAML::Key << "task" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << r.task_name;
  if (r.action_levels != 0) out << YAML::Key << kActionLevelsKey << YAML::Value << r.action_levels;
  emit_params(out, r.task);
  out << YAML::EndMap;
  out << YAML::Key << "algorithm" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << r.algorithm_name;
  emit_params(out, r.algorithm);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace neuroevo
