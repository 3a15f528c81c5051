#include "neuroevo/point_population.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/json_int.hpp"

namespace neuroevo {

const Starts& starts_of(const Task& task, const std::string& owner) {
  const Starts* starts = task.starts();
  if (starts == nullptr)
    throw UsageError(fmt::format(
        "{} draws its start points from the task's start distribution, and this task has none (it runs every "
        "episode from its own start)",
        owner));
  return *starts;
}

PointPopulation::PointPopulation(const Starts& starts, int size, Rng& rng) {
  points_.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) points_.push_back({next_id_++, starts.initial_point(rng)});
}

PointPopulation PointPopulation::single(Point point) {
  PointPopulation pop;
  pop.points_.push_back({pop.next_id_++, std::move(point)});
  return pop;
}

std::span<const IdentifiedPoint> PointPopulation::replace(const Starts& starts, int gap, Rng& rng) {
  const auto n = points_.size();
  const auto g = std::min(static_cast<std::size_t>(std::max(gap, 0)), n == 0 ? 0 : n - 1);
  // Remove g points chosen uniformly without replacement (partial Fisher–Yates), keeping the survivors' order.
  std::vector<std::size_t> index(n);
  for (std::size_t i = 0; i < n; ++i) index[i] = i;
  for (std::size_t i = 0; i < g; ++i) std::swap(index[i], index[i + rng.below(n - i)]);
  std::vector<std::uint8_t> removed(n, 0);
  for (std::size_t i = 0; i < g; ++i) removed[index[i]] = 1;
  std::vector<IdentifiedPoint> survivors;
  survivors.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (removed[i] == 0) survivors.push_back(std::move(points_[i]));
  std::vector<Point> parents;
  parents.reserve(survivors.size());
  for (const auto& s : survivors) parents.push_back(s.point);
  points_ = std::move(survivors);
  for (std::size_t i = 0; i < g; ++i) points_.push_back({next_id_++, starts.offspring_point(parents, rng)});
  return std::span<const IdentifiedPoint>(points_).subspan(points_.size() - g);
}

void PointPopulation::renew(const Starts& starts, Rng& rng) {
  for (auto& p : points_) p = {next_id_++, starts.initial_point(rng)};
}

void PointPopulation::check_sizes(int size, int gap, const std::string& owner) {
  if (gap > 0 && gap >= size)
    throw UsageError(fmt::format("{}: point_gap ({}) must be smaller than point_population ({})", owner, gap, size));
}

std::vector<Point> PointPopulation::values() const {
  std::vector<Point> v;
  v.reserve(points_.size());
  for (const auto& p : points_) v.push_back(p.point);
  return v;
}

nlohmann::json PointPopulation::to_json() const {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points_) pts.push_back({{"id", p.id}, {"values", p.point.values}});
  return {{"next_id", next_id_}, {"points", pts}};
}

PointPopulation PointPopulation::from_json(const nlohmann::json& j, const Task& task) {
  PointPopulation pop;
  pop.next_id_ = json_int<std::uint64_t>(j.at("next_id"));
  const Starts* starts = task.starts();
  for (const auto& p : j.at("points")) {
    Point point{p.at("values").get<std::vector<double>>()};
    const auto id = json_int<std::uint64_t>(p.at("id"));
    if (id >= pop.next_id_ ||
        std::any_of(pop.points_.begin(), pop.points_.end(), [&](const auto& q) { return q.id == id; }))
      throw UsageError(fmt::format("point id {} is repeated or not below next_id {}", id, pop.next_id_));
    if (starts != nullptr)
      starts->check_point(point);
    else if (!point.values.empty())
      throw UsageError("a task without start points runs from the empty point only");
    pop.points_.push_back({id, std::move(point)});
  }
  return pop;
}

}  // namespace neuroevo
