#include "neuroevo/trajectory.hpp"

#include <array>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace neuroevo {

Table trajectory(const Task& task, const Point& start,
                 const std::function<bool(const EpisodeBatch&, ActionBatch&)>& choose, Outcome* outcome) {
  const std::array<Point, 1> points{start};
  auto batch = task.start(points);
  Table table;
  table.columns.emplace_back("step");
  for (auto& n : batch->info_names()) table.columns.push_back(std::move(n));
  ActionBatch action(task.action_space(), 1);
  std::vector<double> row(table.columns.size());
  while (batch->any_active()) {
    if (!choose(*batch, action)) break;
    batch->step(action);
    row[0] = batch->outcome(0).steps;
    batch->info(0, std::span<double>(row).subspan(1));
    table.rows.push_back(row);
  }
  if (outcome != nullptr) *outcome = batch->outcome(0);
  return table;
}

Table policy_trajectory(const Task& task, const Policy& policy, const Point& start) {
  auto controller = policy.controller(1);
  const std::vector<std::string> names = policy.trace_names();
  std::vector<std::vector<double>> traced;  // per decision, what decided it (Policy::trace)
  std::vector<double> observation, values(names.size());
  Table table = trajectory(task, start, [&](const EpisodeBatch& batch, ActionBatch& action) {
    if (!names.empty()) {
      const Observations& obs = batch.observations();
      observation.resize(static_cast<std::size_t>(obs.cols()));
      for (Eigen::Index j = 0; j < obs.cols(); ++j) observation[static_cast<std::size_t>(j)] = obs(0, j);
    }
    decide(*controller, batch, action);
    if (!names.empty()) {
      if (!controller->trace(0, values)) policy.trace(observation, values);
      traced.push_back(values);
    }
    return true;
  });
  table.columns.insert(table.columns.end(), names.begin(), names.end());
  for (std::size_t i = 0; i < table.rows.size() && !names.empty(); ++i)
    table.rows[i].insert(table.rows[i].end(), traced[i].begin(), traced[i].end());
  return table;
}

Table decided_by(const Task& task, const Policy& policy, std::span<const Point> starts) {
  const std::vector<std::string> names = policy.trace_names();
  Table table;
  for (const auto& n : names) {
    table.columns.push_back(n);
    table.columns.push_back(n + "s");
  }
  if (names.empty()) {
    table.rows.resize(starts.size());
    return table;
  }
  for (const Point& start : starts) {
    const Table t = policy_trajectory(task, policy, start);
    std::vector<double> row;
    for (std::size_t j = 0; j < names.size(); ++j) {
      const std::size_t column = t.columns.size() - names.size() + j;
      std::map<double, int> decisions;
      for (const auto& r : t.rows) ++decisions[r[column]];
      double most = std::numeric_limits<double>::quiet_NaN();
      int count = 0;
      for (const auto& [value, n] : decisions)
        if (n > count) {
          most = value;
          count = n;
        }
      row.push_back(most);
      row.push_back(static_cast<double>(decisions.size()));
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

void write_csv(std::ostream& out, const Table& table) {
  for (std::size_t j = 0; j < table.columns.size(); ++j) out << (j > 0 ? "," : "") << table.columns[j];
  out << '\n';
  for (const auto& row : table.rows) {
    for (std::size_t j = 0; j < row.size(); ++j) out << (j > 0 ? "," : "") << fmt::format("{}", row[j]);
    out << '\n';
  }
}

}  // namespace neuroevo
