#pragma once
// The `neuroevo` subcommands (docs/design.md §2). Each returns the process exit code; bad input throws UsageError (exit
// 2).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "neuroevo/registry.hpp"

namespace neuroevo::cli {

int list_command(const Registry& registry, std::ostream& out);
int describe_command(const Registry& registry, const std::string& name, std::ostream& out);
int simulate_command(const Registry& registry, const std::string& task, const std::vector<std::string>& sets,
                     const std::string& start, const std::string& actions, std::ostream& out);
// `trajectory` non-empty: instead of the JSON, the policy's episode from that start point as CSV (policy_trajectory:
// the task's columns, then what decided each decision, a policy tree's level<l>_host).
int evaluate_command(const Registry& registry, const std::filesystem::path& champion_file, const std::string& task_name,
                     const std::vector<std::string>& sets, const std::string& trajectory, std::ostream& out);

// Plug-in files found in the folders of NEUROEVO_PLUGIN_PATH (colon-separated): every *.so, sorted by name.
std::vector<std::filesystem::path> plugins_on_search_path();

}  // namespace neuroevo::cli
