#include "commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/host/action_file.hpp"
#include "neuroevo/host/config.hpp"
#include "neuroevo/host/io.hpp"
#include "neuroevo/trajectory.hpp"

namespace neuroevo::cli {
namespace {

std::string origin_note(const std::string& origin) {
  return origin == "built-in" ? std::string() : fmt::format("  [plug-in {}]", origin);
}

void print_specs(const ParamSchema& schema, std::ostream& out) {
  for (const auto& s : schema.specs())
    out << fmt::format("{:<20} {:<7} {:<12} {:<22} {}\n", s.key, to_string(s.type), format_value(s.default_value),
                       s.range_text(), s.doc);
}

void print_schema(const ParamSchema& schema, std::ostream& out) {
  out << fmt::format("{:<20} {:<7} {:<12} {:<22} {}\n", "key", "type", "default", "range", "doc");
  print_specs(schema, out);
}

// The task named `name` with --set KEY=VALUE (or task.KEY=VALUE) overrides, as the run command reads them.
std::unique_ptr<Task> make_task(const Registry& registry, const std::string& name,
                                const std::vector<std::string>& sets) {
  ExperimentConfig config;
  config.file = "--task";
  config.task["name"] = GivenValue{name, "--task " + name};
  for (const auto& s : sets) apply_override(config, s, "task");
  return neuroevo::make_task(resolve_task(config, registry), registry);
}

}  // namespace

int list_command(const Registry& registry, std::ostream& out) {
  for (const auto& [name, e] : registry.algorithms())
    out << fmt::format("algorithm  {:<24} {}{}\n", name, e.summary, origin_note(e.origin));
  for (const auto& [name, e] : registry.tasks())
    out << fmt::format("task       {:<24} {}{}\n", name, e.summary, origin_note(e.origin));
  return 0;
}

int describe_command(const Registry& registry, const std::string& name, std::ostream& out) {
  if (name == "experiment") {
    out << "experiment: the `experiment` section of every config\n";
    print_schema(experiment_schema(), out);
    return 0;
  }
  if (auto it = registry.algorithms().find(name); it != registry.algorithms().end()) {
    out << fmt::format("algorithm {}: {}{}\n", name, it->second.summary, origin_note(it->second.origin));
    print_schema(it->second.schema, out);
    return 0;
  }
  if (auto it = registry.tasks().find(name); it != registry.tasks().end()) {
    const TaskEntry& e = it->second;
    out << fmt::format("task {}: {}{}\n", name, e.summary, origin_note(e.origin));
    std::unique_ptr<Task> task;
    try {
      task = e.create(e.schema.defaults());
    } catch (const UsageError& error) {
      // A task that needs keys to be built (the Gymnasium bridge's environment id): its spaces depend on them.
      out << fmt::format("observations and actions: set by its keys (with the defaults: {})\n", error.what());
      print_schema(e.schema, out);
      out << fmt::format("a box action space also takes '{}' (the discretization adapter)\n", kActionLevelsKey);
      return 0;
    }
    const ActionSpace space = task->action_space();
    out << fmt::format("observations: {} ({})\n", task->observation_size(), fmt::join(task->observation_names(), ", "));
    out << fmt::format("actions: {}\n", space.describe());
    out << fmt::format("start points: {}\n", task->starts() != nullptr ? "a start distribution (point populations)"
                                                                       : "none (every episode from the task's start)");
    print_schema(e.schema, out);
    if (!space.is_discrete()) print_specs(action_levels_schema(), out);
    return 0;
  }
  throw UsageError(
      fmt::format("describe: '{}' is neither a registered algorithm nor a task (see `neuroevo list`)", name));
}

int simulate_command(const Registry& registry, const std::string& task_name, const std::vector<std::string>& sets,
                     const std::string& start, const std::string& actions_source, std::ostream& out) {
  const auto task = make_task(registry, task_name, sets);
  const ActionSpace space = task->action_space();
  if (task->starts() == nullptr && !start.empty())
    throw UsageError(fmt::format("task '{}' has no start points: leave out --start", task_name));
  if (task->starts() != nullptr && start.empty())
    throw UsageError(fmt::format("simulate: give the start point with --start (task '{}')", task_name));
  const Point point = task->starts() != nullptr ? task->starts()->parse_point(start) : Point{};
  // One action per line: a label of a discrete space, or a value per dimension of a box.
  std::vector<int> indices;
  std::vector<std::vector<double>> values;
  auto parse = [&](std::istream& in, const std::string& source) {
    if (space.is_discrete())
      indices = parse_action_file(in, source, space);
    else
      values = parse_box_action_file(in, source, space);
  };
  if (actions_source == "-") {
    parse(std::cin, "<stdin>");
  } else {
    std::ifstream file(actions_source);
    if (!file) throw UsageError(fmt::format("{}: cannot open action file", actions_source));
    parse(file, actions_source);
  }
  std::size_t next = 0;
  const std::size_t count = space.is_discrete() ? indices.size() : values.size();
  const Table table = trajectory(*task, point, [&](const EpisodeBatch&, ActionBatch& action) {
    if (next >= count) return false;
    if (space.is_discrete()) {
      action.index[0] = indices[next];
    } else {
      for (std::size_t i = 0; i < values[next].size(); ++i)
        action.values(0, static_cast<Eigen::Index>(i)) = values[next][i];
    }
    ++next;
    return true;
  });
  write_csv(out, table);
  return 0;
}

int evaluate_command(const Registry& registry, const std::filesystem::path& champion_file, const std::string& task_name,
                     const std::vector<std::string>& sets, const std::string& trajectory, std::ostream& out) {
  const auto task = make_task(registry, task_name, sets);
  const nlohmann::json j = read_json(champion_file, "champion policy");
  std::unique_ptr<Policy> policy;
  try {
    policy = registry.load_policy(j);
  } catch (const UsageError& e) {
    throw UsageError(fmt::format("{}: {}", champion_file.string(), e.what()));
  }
  const ActionSpace space = task->action_space();
  if (policy->observation_size() != task->observation_size() || !policy->supports(space))
    throw UsageError(fmt::format("{}: the policy takes {} observations and has {} actions; task '{}' has {} and {}",
                                 champion_file.string(), policy->observation_size(), policy->action_count(), task_name,
                                 task->observation_size(), space.describe()));
  if (!trajectory.empty()) {
    if (task->starts() == nullptr)
      throw UsageError(fmt::format("evaluate --trajectory: task '{}' has no start points", task_name));
    write_csv(out, policy_trajectory(*task, *policy, task->starts()->parse_point(trajectory)));
    return 0;
  }
  const auto points = default_points(*task);
  const auto outcomes = run_episodes(*task, *policy, points);
  // A policy tree also says which lower host took most of each episode's decisions (trajectory.hpp, decided_by).
  const Table decided = decided_by(*task, *policy, points);
  nlohmann::json tests = nlohmann::json::array();
  int solved = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    nlohmann::json test{{"start", points[k].values},
                        {"solved", outcomes[k].solved},
                        {"steps", outcomes[k].steps},
                        {"fitness", outcomes[k].fitness}};
    if (task->starts() != nullptr) test["counts"] = task->starts()->test_point_counts(points[k]);
    for (std::size_t c = 0; c < decided.columns.size(); ++c) {  // host indices and counts: whole numbers
      const double v = decided.rows[k][c];
      test[decided.columns[c]] = std::isfinite(v) ? nlohmann::json(std::llround(v)) : nlohmann::json();
    }
    tests.push_back(std::move(test));
    solved += outcomes[k].solved ? 1 : 0;
  }
  nlohmann::json result = {
      {"policy", champion_file.string()}, {"task", task_name}, {"solved", solved}, {"test_points", tests}};
  if (const Starts* starts = task->starts(); starts != nullptr && !points.empty()) {
    // The test set read as a run's summary reads it (test_count, test_solved, test_counted, test_champion_solved).
    int counted = 0, counted_solved = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
      if (starts->test_point_counts(points[k])) {
        ++counted;
        counted_solved += outcomes[k].solved ? 1 : 0;
      }
    result["test_count"] = points.size();
    result["test_solved"] = solved;
    result["test_counted"] = counted;
    result["test_champion_solved"] = counted_solved;
  }
  const TaskReport report = task->report(*policy);
  for (const auto& [k, v] : report.metrics.items()) result[k] = v;
  out << result.dump(2) << '\n';
  return 0;
}

std::vector<std::filesystem::path> plugins_on_search_path() {
  std::vector<std::filesystem::path> found;
  const char* env = std::getenv("NEUROEVO_PLUGIN_PATH");
  if (env == nullptr) return found;
  const std::string path = env;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    const std::size_t end = std::min(path.find(':', pos), path.size());
    const std::filesystem::path dir = path.substr(pos, end - pos);
    pos = end + 1;
    std::error_code ec;
    if (dir.empty() || !std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> here;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.is_regular_file() && e.path().extension() == ".so") here.push_back(e.path());
    std::sort(here.begin(), here.end());
    found.insert(found.end(), here.begin(), here.end());
  }
  return found;
}

}  // namespace neuroevo::cli
