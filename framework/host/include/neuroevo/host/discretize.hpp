#pragma once
// The discretization adapter: a task with a box action space seen as a discrete one, so that a discrete-action
// algorithm (SBB, random search) runs on a continuous-control task. Each of the d dimensions gets k evenly spaced
// levels from its low to its high bound (both included); the k^d combinations are the discrete actions, action
// a choosing level (a / k^i) mod k in dimension i. Chosen in YAML with `task.action_levels: k` (config.hpp).
#include <memory>
#include <vector>

#include "neuroevo/policy.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

class DiscretizedTask final : public Task {
 public:
  // Throws UsageError unless `inner` has a box action space and 2 ≤ levels, with at most 4096 actions in all.
  DiscretizedTask(std::unique_ptr<Task> inner, int levels);

  int observation_size() const override { return inner_->observation_size(); }
  std::vector<std::string> observation_names() const override { return inner_->observation_names(); }
  ObservationBounds observation_bounds() const override { return inner_->observation_bounds(); }
  std::vector<Picture> pictures() const override { return inner_->pictures(); }
  ActionSpace action_space() const override { return space_; }
  int max_steps() const override { return inner_->max_steps(); }
  std::pair<double, double> fitness_range() const override { return inner_->fitness_range(); }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override;
  const Starts* starts() const override { return inner_->starts(); }
  std::optional<Point> success_point() const override { return inner_->success_point(); }
  bool has_goal() const override { return inner_->has_goal(); }
  bool solves(const Policy& policy) const override;  // the inner task's test, the policy acting through the levels
  bool goal_is_success_point() const override { return inner_->goal_is_success_point(); }
  // The inner task's report of the champion acting through the levels.
  TaskReport report(const Policy& champion) const override;

  // The box values of discrete action `a`.
  void values(int a, std::span<double> out) const;
  const Task& inner() const { return *inner_; }

 private:
  std::unique_ptr<Task> inner_;
  ActionSpace box_;
  int levels_;
  std::vector<std::vector<double>> level_values_;  // per dimension, k values
  ActionSpace space_;
};

}  // namespace neuroevo
