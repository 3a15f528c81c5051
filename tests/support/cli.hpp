#pragma once
// Test support: run the real `neuroevo` executable and capture its exit code and output.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace neuroevo::test {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs build/bin/neuroevo with `args` (each quoted for the shell); `input` goes to its stdin; `env` is a list of
// NAME=value assignments for its environment.
CliResult run_cli(const std::vector<std::string>& args, const std::string& input = "",
                  const std::vector<std::string>& env = {});
// The same with `prefix` before the executable: a launcher such as mpirun_prefix(3), or `bash -c 'ulimit ...'`.
CliResult run_cli_with(const std::vector<std::string>& prefix, const std::vector<std::string>& args);
// `mpirun -np ranks --oversubscribe` (allowed to run as root, as CI does).
std::vector<std::string> mpirun_prefix(int ranks);

// A `neuroevo` process in the background (stdout and stderr to /dev/null), for tests that signal it.
class BackgroundCli {
 public:
  explicit BackgroundCli(const std::vector<std::string>& args, const std::vector<std::string>& prefix = {});
  ~BackgroundCli();  // kills and reaps it if it still runs
  BackgroundCli(const BackgroundCli&) = delete;
  BackgroundCli& operator=(const BackgroundCli&) = delete;
  // Polls `ready` every 2 ms, for at most 5 minutes; returns whether it came true.
  static bool wait_until(const std::function<bool()>& ready);
  void signal(int sig) const;
  // Waits for the process to end: its exit code, or -1 when a signal killed it.
  int wait();

 private:
  int pid_ = -1;
};

// A fresh, empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  // Writes a file inside the folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& content) const;

 private:
  std::filesystem::path path_;
};

std::string slurp(const std::filesystem::path& file);
// generations.csv without its last column (wall_seconds), which legitimately differs between identical runs.
std::string generations_without_wall(const std::filesystem::path& file);
// The data rows of a CSV file (its lines less the header; 0 for a missing or empty file).
std::size_t csv_rows(const std::filesystem::path& file);
nlohmann::json read_json_file(const std::filesystem::path& file);
// summary.json without the fields that legitimately differ between identical runs (wall time).
nlohmann::json comparable_summary(const std::filesystem::path& dir);
// Repository paths.
std::filesystem::path source_path(const std::string& relative);
// A plug-in library by name: the real plug-ins (build/plugins) or the test fixtures (build/test-plugins).
std::filesystem::path plugin_path(const std::string& name);

}  // namespace neuroevo::test
