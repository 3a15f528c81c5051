#pragma once
// The point population (paper §2.2.1, docs/design.md §3): a fixed number of start points, each with a stable id; each
// generation `replace` removes `gap` points chosen uniformly at random and adds as many new ones made by the task's
// offspring routine from the surviving points. It draws from the task's start distribution (Task::starts).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/random.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

struct IdentifiedPoint {
  std::uint64_t id = 0;
  Point point;
};

// The task's start distribution; throws UsageError naming `owner` (the algorithm) when the task has none.
const Starts& starts_of(const Task& task, const std::string& owner);

class PointPopulation {
 public:
  PointPopulation() = default;
  // Draws `size` points with the initial routine.
  PointPopulation(const Starts& starts, int size, Rng& rng);
  // A population of one fixed point that is never replaced (a task without a start distribution).
  static PointPopulation single(Point point);

  // Removes `gap` points uniformly at random, then adds `gap` offspring of the survivors. Returns the new points.
  std::span<const IdentifiedPoint> replace(const Starts& starts, int gap, Rng& rng);
  // Replaces every point by a new draw of the initial routine, each with a new id (a fresh sample of starts).
  void renew(const Starts& starts, Rng& rng);

  // Throws UsageError unless 0 ≤ gap < size (or gap = 0); `owner` names the algorithm in the message.
  static void check_sizes(int size, int gap, const std::string& owner);

  std::span<const IdentifiedPoint> points() const { return points_; }
  std::vector<Point> values() const;
  std::size_t size() const { return points_.size(); }

  nlohmann::json to_json() const;
  // Checks every point against the task (Starts::check_point; the empty point for a task without starts).
  static PointPopulation from_json(const nlohmann::json& j, const Task& task);

 private:
  std::vector<IdentifiedPoint> points_;
  std::uint64_t next_id_ = 1;
};

}  // namespace neuroevo
