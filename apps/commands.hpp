#pragma once
// The `neuroevo` subcommands (SPEC §2). Each returns the process exit code; bad input throws UsageError (exit 2).
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace neuroevo::cli {

int list_command(std::ostream& out);
int describe_command(const std::string& name, std::ostream& out);
int simulate_command(const std::string& task, const std::vector<std::string>& sets, const std::string& start,
                     const std::string& actions, std::ostream& out);
int evaluate_command(const std::filesystem::path& champion, const std::string& task,
                     const std::vector<std::string>& sets, std::ostream& out);

}  // namespace neuroevo::cli
