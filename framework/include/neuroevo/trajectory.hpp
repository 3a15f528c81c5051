#pragma once
// One episode played decision by decision, written as CSV: a header `step,<the task's info columns>` and one row per
// decision holding the state after it (`step` = decisions taken, from 1), until the episode ends or no action is left.
#include <functional>
#include <optional>
#include <ostream>

#include "neuroevo/policy.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

// `next_action` gets the current observation (one row) and returns the action, or nullopt to stop early.
// Returns the episode's outcome so far.
Outcome write_trajectory(std::ostream& out, const Task& task, const Point& start,
                         const std::function<std::optional<int>(const Observations&)>& next_action);

// The same for a policy.
Outcome write_policy_trajectory(std::ostream& out, const Task& task, const Policy& policy, const Point& start);

}  // namespace neuroevo
