#pragma once
// The point population (paper §2.2.1, docs/design.md §3): a fixed number of start points, each with a stable id; each
// generation `replace` removes `gap` points chosen uniformly at random and adds as many new ones made by the task's
// offspring routine from the surviving points. It draws from the task's start distribution (Task::starts).
//
// PointRules switch on what the SBB code family (Lichodzijewski's SCM, GitHub DanielArndt/scm, scm.cpp) does
// instead; every switch is off by default, which is the paper's rule (docs/decisions.md, "points as the code family
// ran them"):
//   fresh    a new point is a fresh draw of the initial routine with this probability (SCM's genPoints: 0.1);
//   parent   key: the parent of a new point is drawn by a roulette wheel on the points' keys (uniform when the keys
//            sum to less than 1e-5);
//   removal  key: the `gap` points of lowest key go (ties: the earlier in the population's order).
// A point's key (SCM's selPoints, computed by `score` from the generation's outcome table over every candidate):
//   s = (1 + n − c) / n, where c of the n candidates have an outcome above 0.999999 × the point's mean outcome
//       (s = 0 when that mean is ≤ 1e-11, or no candidate is above it);
//   d = (Σ over the K = 1 + size/10 nearest other points of (distance / the largest distance)²) / K, squared
//       (Starts::distance; d = 0 when all points are equal);
//   key = s × d: points that few candidates do well on, far from the others, are kept and bred.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/random.hpp"
#include "neuroevo/settings.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

struct IdentifiedPoint {
  std::uint64_t id = 0;
  Point point;
};

// The task's start distribution; throws UsageError naming `owner` (the algorithm) when the task has none.
const Starts& starts_of(const Task& task, const std::string& owner);

struct PointRules {
  enum class Pick { Uniform, Key };
  double fresh = 0.0;
  Pick parent = Pick::Uniform;
  Pick removal = Pick::Uniform;
  bool needs_keys() const { return parent == Pick::Key || removal == Pick::Key; }
  bool is_default() const { return fresh == 0.0 && !needs_keys(); }
};

struct OutcomeTable;

class PointPopulation {
 public:
  PointPopulation() = default;
  // Draws `size` points with the initial routine.
  PointPopulation(const Starts& starts, int size, Rng& rng);
  // A population of one fixed point that is never replaced (a task without a start distribution).
  static PointPopulation single(Point point);

  // Removes `gap` points uniformly at random, then adds `gap` offspring of the survivors (as `rules` say). Returns
  // the new points.
  std::span<const IdentifiedPoint> replace(const Starts& starts, int gap, Rng& rng, const PointRules& rules = {});
  // Sets every point's key from `table` (candidates × these points, in this order); see the top of this file.
  void score(const OutcomeTable& table, const Starts& starts);
  // The keys of the last `score` (empty before it and after a replace).
  std::span<const double> keys() const { return keys_; }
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
  std::vector<double> keys_;
  std::uint64_t next_id_ = 1;
};

// Declares the point rules' keys (point_fresh, point_parent, point_removal) in an algorithm's settings, bound to the
// PointRules member `field`.
template <class S, class Field>
void add_point_rules(SettingsSchema<S>& schema, Field field) {
  using P = PointRules::Pick;
  const std::vector<std::pair<std::string, P>> picks{{"uniform", P::Uniform}, {"key", P::Key}};
  schema
      .real("point_fresh", member(field, &PointRules::fresh), 0.0, 0.0, 1.0,
            "Probability a new point is a fresh draw of the task's initial routine, not an offspring (SCM: 0.1).")
      .choice("point_parent", member(field, &PointRules::parent), "uniform", picks,
              "How a new point's parent is chosen: uniform (the paper), or key (a roulette wheel on the points' "
              "keys, SCM).")
      .choice("point_removal", member(field, &PointRules::removal), "uniform", picks,
              "Which points go each generation: uniform (the paper), or key (the lowest keys, SCM).");
}

}  // namespace neuroevo
