#pragma once
// One episode played decision by decision, as a table: the columns `step,<the task's info columns>` and one row per
// decision holding the state after it (`step` = decisions taken, from 1), until the episode ends or the chooser stops.
#include <functional>
#include <ostream>
#include <span>

#include "neuroevo/policy.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

// `choose` gets the batch of one (its observations and whether a new trial begins) and fills the action of lane 0; it
// returns false to stop early.
// `outcome`, when given, receives the episode's outcome so far.
Table trajectory(const Task& task, const Point& start,
                 const std::function<bool(const EpisodeBatch&, ActionBatch&)>& choose, Outcome* outcome = nullptr);

// The same for a policy.
Table policy_trajectory(const Task& task, const Policy& policy, const Point& start);

// What decided a policy's episodes (Policy::trace), one row per start: for each trace column, the value that took the
// most decisions of the episode (ties: the smaller value) and how many different values took one, as the columns
// `<name>` and `<name>s` (a policy tree: `level0_host`, the level-0 host that took most decisions, and
// `level0_hosts`). No columns for a policy without a trace.
Table decided_by(const Task& task, const Policy& policy, std::span<const Point> starts);

// A table as CSV: a header line, then one line per row, each number as the shortest text that reads back the same.
void write_csv(std::ostream& out, const Table& table);

}  // namespace neuroevo
