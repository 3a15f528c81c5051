#include "commands.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "neuroevo/config.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/io.hpp"
#include "neuroevo/registry.hpp"
#include "neuroevo/trajectory.hpp"

namespace neuroevo::cli {
namespace {

std::string origin_note(const std::string& origin) {
  return origin == "built-in" ? std::string() : fmt::format("  [plug-in {}]", origin);
}

void print_schema(const ParamSchema& schema, std::ostream& out) {
  out << fmt::format("{:<20} {:<7} {:<12} {:<22} {}\n", "key", "type", "default", "range", "doc");
  for (const auto& s : schema.specs())
    out << fmt::format("{:<20} {:<7} {:<12} {:<22} {}\n", s.key, to_string(s.type), format_value(s.default_value),
                       s.range_text(), s.doc);
}

// Task parameters from --set KEY=VALUE (or task.KEY=VALUE).
Params task_params(const TaskEntry& entry, const std::vector<std::string>& sets) {
  GivenValues given;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError(fmt::format("--set {}: expected KEY=VALUE", s));
    std::string key = s.substr(0, eq);
    if (key.starts_with("task.")) key = key.substr(5);
    given[key] = GivenValue{s.substr(eq + 1), "--set " + s};
  }
  return entry.schema.resolve(given, fmt::format("task '{}'", entry.name));
}

std::unique_ptr<Task> make_task(const std::string& name, const std::vector<std::string>& sets) {
  const auto& entry = Registry::global().task(name);
  return entry.create(task_params(entry, sets));
}

std::vector<int> read_actions(const std::string& source, const Task& task) {
  std::ifstream file;
  std::istream* in = &std::cin;
  const std::string name = source == "-" ? std::string("<stdin>") : source;
  if (source != "-") {
    file.open(source);
    if (!file) throw UsageError(fmt::format("{}: cannot open action file", source));
    in = &file;
  }
  const auto values = task.action_values();
  std::vector<int> actions;
  std::string line;
  int line_no = 0;
  while (std::getline(*in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    const std::string item = line.substr(first, last - first + 1);
    double v = 0;
    std::size_t used = 0;
    int index = -1;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == item.size())
      for (std::size_t a = 0; a < values.size(); ++a)
        if (values[a] == v) index = static_cast<int>(a);
    if (index < 0)
      throw UsageError(fmt::format("{}:{}: '{}' is not an action of this task (expected one of {})", name, line_no,
                                   item, fmt::join(values, ", ")));
    actions.push_back(index);
  }
  return actions;
}

}  // namespace

int list_command(std::ostream& out) {
  const auto& r = Registry::global();
  for (const auto& [name, e] : r.algorithms())
    out << fmt::format("algorithm  {:<24} {}{}\n", name, e.summary, origin_note(e.origin));
  for (const auto& [name, e] : r.tasks())
    out << fmt::format("task       {:<24} {}{}\n", name, e.summary, origin_note(e.origin));
  return 0;
}

int describe_command(const std::string& name, std::ostream& out) {
  const auto& r = Registry::global();
  if (name == "experiment") {
    out << "experiment: the `experiment` section of every config\n";
    print_schema(experiment_schema(), out);
    return 0;
  }
  if (auto it = r.algorithms().find(name); it != r.algorithms().end()) {
    out << fmt::format("algorithm {}: {}{}\n", name, it->second.summary, origin_note(it->second.origin));
    print_schema(it->second.schema, out);
    return 0;
  }
  if (auto it = r.tasks().find(name); it != r.tasks().end()) {
    out << fmt::format("task {}: {}{}\n", name, it->second.summary, origin_note(it->second.origin));
    print_schema(it->second.schema, out);
    return 0;
  }
  throw UsageError(
      fmt::format("describe: '{}' is neither a registered algorithm nor a task (see `neuroevo list`)", name));
}

int simulate_command(const std::string& task_name, const std::vector<std::string>& sets, const std::string& start,
                     const std::string& actions_source, std::ostream& out) {
  const auto task = make_task(task_name, sets);
  if (task->continuous_actions())
    throw UsageError(
        fmt::format("simulate plays sequences of discrete actions; task '{}' takes continuous values", task_name));
  const Point point = task->parse_point(start);
  const auto actions = read_actions(actions_source, *task);
  std::size_t next = 0;
  std::ostringstream csv;  // printed only once everything has succeeded
  write_trajectory(csv, *task, point, [&](const Observations&) -> std::optional<int> {
    if (next >= actions.size()) return std::nullopt;
    return actions[next++];
  });
  out << csv.str();
  return 0;
}

int evaluate_command(const std::filesystem::path& champion_file, const std::string& task_name,
                     const std::vector<std::string>& sets, std::ostream& out) {
  const auto task = make_task(task_name, sets);
  const nlohmann::json j = read_json(champion_file, "champion policy");
  std::unique_ptr<Policy> policy;
  try {
    policy = Registry::global().load_policy(j);
  } catch (const UsageError& e) {
    throw UsageError(fmt::format("{}: {}", champion_file.string(), e.what()));
  }
  if (policy->observation_size() != task->observation_size() || policy->num_actions() != task->num_actions())
    throw UsageError(fmt::format("{}: the policy takes {} observations and has {} actions; task '{}' has {} and {}",
                                 champion_file.string(), policy->observation_size(), policy->num_actions(), task_name,
                                 task->observation_size(), task->num_actions()));
  const auto points = task->test_points();
  const auto outcomes = run_episodes(*task, *policy, points);
  nlohmann::json tests = nlohmann::json::array();
  int solved = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    tests.push_back({{"start", points[k].values},
                     {"solved", outcomes[k].solved},
                     {"steps", outcomes[k].steps},
                     {"fitness", outcomes[k].fitness}});
    solved += outcomes[k].solved ? 1 : 0;
  }
  nlohmann::json result = {
      {"policy", champion_file.string()}, {"task", task_name}, {"solved", solved}, {"test_points", tests}};
  const nlohmann::json report = task->report(*policy, nullptr);
  for (const auto& [k, v] : report.items()) result[k] = v;
  out << result.dump(2) << '\n';
  return 0;
}

}  // namespace neuroevo::cli
