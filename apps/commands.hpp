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
int evaluate_command(const Registry& registry, const std::filesystem::path& champion, const std::string& task,
                     const std::vector<std::string>& sets, std::ostream& out);

// Plug-in files found in the folders of NEUROEVO_PLUGIN_PATH (colon-separated): every *.so, sorted by name.
std::vector<std::filesystem::path> plugins_on_search_path();

}  // namespace neuroevo::cli
