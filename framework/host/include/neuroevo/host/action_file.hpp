#pragma once
// Action files for `neuroevo simulate` (docs/design.md §2): one action per line, named by its label in the task's
// discrete action space (the Acrobot: -1, 0 or 1), or for a box task a number per dimension separated by commas (the
// truck's steering angle, "0.35"); blank lines and lines starting with '#' are skipped.
#include <istream>
#include <string>
#include <vector>

#include "neuroevo/task.hpp"

namespace neuroevo {

// The action indices, in order. Throws UsageError naming `source`, the line and the expected labels.
std::vector<int> parse_action_file(std::istream& in, const std::string& source, const ActionSpace& space);

// A box task's actions, in order: each holds one value per dimension, within the box's bounds. Throws UsageError
// naming `source`, the line and what was expected.
std::vector<std::vector<double>> parse_box_action_file(std::istream& in, const std::string& source,
                                                       const ActionSpace& space);

}  // namespace neuroevo
