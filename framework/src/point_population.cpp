#include "neuroevo/point_population.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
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

std::span<const IdentifiedPoint> PointPopulation::replace(const Starts& starts, int gap, Rng& rng,
                                                          const PointRules& rules) {
  const auto n = points_.size();
  const auto g = std::min(static_cast<std::size_t>(std::max(gap, 0)), n == 0 ? 0 : n - 1);
  const bool keyed = keys_.size() == n && n > 0;
  std::vector<std::uint8_t> removed(n, 0);
  if (rules.removal == PointRules::Pick::Key && keyed) {
    // The g points of lowest key (ties: the earlier point goes first).
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys_[a] < keys_[b]; });
    for (std::size_t i = 0; i < g; ++i) removed[order[i]] = 1;
  } else {
    // Remove g points chosen uniformly without replacement (partial Fisher–Yates), keeping the survivors' order.
    std::vector<std::size_t> index(n);
    for (std::size_t i = 0; i < n; ++i) index[i] = i;
    for (std::size_t i = 0; i < g; ++i) std::swap(index[i], index[i + rng.below(n - i)]);
    for (std::size_t i = 0; i < g; ++i) removed[index[i]] = 1;
  }
  std::vector<IdentifiedPoint> survivors;
  std::vector<double> wheel;  // cumulative keys of the survivors
  survivors.reserve(n);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (removed[i] == 0) {
      survivors.push_back(std::move(points_[i]));
      if (keyed) wheel.push_back(sum += keys_[i]);
    }
  std::vector<Point> parents;
  parents.reserve(survivors.size());
  for (const auto& s : survivors) parents.push_back(s.point);
  points_ = std::move(survivors);
  keys_.clear();
  // SCM's genPoints: an even wheel when the keys sum to (nearly) nothing.
  const bool roulette = rules.parent == PointRules::Pick::Key && keyed && sum >= 1e-5;
  for (std::size_t i = 0; i < g; ++i) {
    Point point;
    if (rules.fresh > 0.0 && rng.uniform() < rules.fresh) {
      point = starts.initial_point(rng);
    } else if (roulette) {
      const double r = rng.uniform() * sum;
      const auto k = static_cast<std::size_t>(std::upper_bound(wheel.begin(), wheel.end(), r) - wheel.begin());
      const std::size_t chosen = std::min(k, parents.size() - 1);
      point = starts.offspring_point(std::span<const Point>(&parents[chosen], 1), rng);
    } else {
      point = starts.offspring_point(parents, rng);
    }
    points_.push_back({next_id_++, std::move(point)});
  }
  return std::span<const IdentifiedPoint>(points_).subspan(points_.size() - g);
}

void PointPopulation::score(const OutcomeTable& table, const Starts& starts) {
  const std::size_t n = points_.size();
  if (table.num_points != n) throw std::logic_error("PointPopulation::score: the table is for other points");
  keys_.assign(n, 0.0);
  if (n == 0 || table.num_candidates == 0) return;
  const auto hosts = table.num_candidates;
  // Distances to every other point, normalised by the largest.
  std::vector<double> dist(n * n, 0.0);
  double largest = 0.0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const double d = starts.distance(points_[a].point, points_[b].point);
      dist[a * n + b] = dist[b * n + a] = d;
      largest = std::max(largest, d);
    }
  const std::size_t nearest = std::min<std::size_t>(1 + n / 10, n - 1);
  std::vector<double> row;
  for (std::size_t k = 0; k < n; ++k) {
    double mean = 0.0;
    for (std::size_t c = 0; c < hosts; ++c) mean += table.at(c, k).fitness;
    mean = 0.999999 * mean / static_cast<double>(hosts);
    std::size_t above = 0;
    if (mean > 1e-11)
      for (std::size_t c = 0; c < hosts; ++c) above += table.at(c, k).fitness > mean ? 1 : 0;
    const double share = above == 0 ? 0.0 : static_cast<double>(1 + hosts - above) / static_cast<double>(hosts);
    double penalty = 0.0;
    if (largest > 0.0 && nearest > 0) {
      row.clear();
      for (std::size_t b = 0; b < n; ++b)
        if (b != k) row.push_back(dist[k * n + b] / largest);
      std::partial_sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(nearest), row.end());
      for (std::size_t j = 0; j < nearest; ++j) penalty += row[j] * row[j];
      penalty /= static_cast<double>(nearest);
      penalty *= penalty;
    }
    keys_[k] = share * penalty;
  }
}

void PointPopulation::renew(const Starts& starts, Rng& rng) {
  for (auto& p : points_) p = {next_id_++, starts.initial_point(rng)};
  keys_.clear();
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
  nlohmann::json j = {{"next_id", next_id_}, {"points", pts}};
  if (!keys_.empty()) j["keys"] = keys_;  // only with the key rules (a default run's checkpoint is unchanged)
  return j;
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
  if (j.contains("keys")) {
    pop.keys_ = j.at("keys").get<std::vector<double>>();
    if (pop.keys_.size() != pop.points_.size() ||
        std::any_of(pop.keys_.begin(), pop.keys_.end(), [](double k) { return !std::isfinite(k) || k < 0.0; }))
      throw UsageError(fmt::format("{} point keys for {} points, or a key that is negative or not finite",
                                   pop.keys_.size(), pop.points_.size()));
  }
  return pop;
}

}  // namespace neuroevo
