#include "support/cli.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace neuroevo::test {
namespace {

std::string quote(const std::string& s) {
  std::ostringstream q;
  q << '\'';
  for (char c : s) {
    if (c == '\'')
      q << "'\\''";
    else
      q << c;
  }
  q << '\'';
  return q.str();
}

}  // namespace

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string generations_without_wall(const std::filesystem::path& file) {
  std::istringstream in(slurp(file));
  std::string line, out;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

std::size_t csv_rows(const std::filesystem::path& file) {
  std::istringstream in(slurp(file));
  std::size_t n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n == 0 ? 0 : n - 1;
}

nlohmann::json read_json_file(const std::filesystem::path& file) {
  return nlohmann::json::parse(slurp(file));
}

BackgroundCli::BackgroundCli(const std::vector<std::string>& args, const std::vector<std::string>& prefix) {
  std::vector<std::string> all(prefix);
  all.emplace_back(NEUROEVO_BIN);
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(all.size() + 1);
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, all.front().c_str(), &quiet, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&quiet);
  if (rc != 0) throw std::runtime_error("cannot start " + std::string(NEUROEVO_BIN));
  pid_ = pid;
}

BackgroundCli::~BackgroundCli() {
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

bool BackgroundCli::wait_until(const std::function<bool()>& ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!ready()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void BackgroundCli::signal(int sig) const {
  kill(pid_, sig);
}

int BackgroundCli::wait() {
  int status = 0;
  if (waitpid(pid_, &status, 0) != pid_) return -1;
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json comparable_summary(const std::filesystem::path& dir) {
  auto j = read_json_file(dir / "summary.json");
  j.erase("wall_seconds");
  return j;
}

std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(NEUROEVO_SOURCE_DIR) / relative;
}

std::filesystem::path plugin_path(const std::string& name) {
  const auto real = std::filesystem::path(NEUROEVO_PLUGIN_DIR) / (name + ".so");
  return std::filesystem::exists(real) ? real : std::filesystem::path(NEUROEVO_TEST_PLUGIN_DIR) / (name + ".so");
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("neuroevo-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path TempDir::write(const std::string& name, const std::string& content) const {
  auto file = path_ / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << content;
  return file;
}

namespace {

CliResult run_command(const std::vector<std::string>& prefix, const std::vector<std::string>& args,
                      const std::string& input, const std::vector<std::string>& env) {
  TempDir io;
  const auto in = io.write("stdin", input);
  std::string cmd = "env";
  for (const auto& e : env) cmd += " " + quote(e);
  for (const auto& p : prefix) cmd += " " + quote(p);
  cmd += " " + quote(NEUROEVO_BIN);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd +=
      " < " + quote(in.string()) + " > " + quote((io / "stdout").string()) + " 2> " + quote((io / "stderr").string());
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(io / "stdout");
  r.err = slurp(io / "stderr");
  return r;
}

}  // namespace

CliResult run_cli(const std::vector<std::string>& args, const std::string& input, const std::vector<std::string>& env) {
  return run_command({}, args, input, env);
}

CliResult run_cli_with(const std::vector<std::string>& prefix, const std::vector<std::string>& args) {
  return run_command(prefix, args, "", {});
}

std::vector<std::string> mpirun_prefix(int ranks) {
  return {"env",
          "OMPI_ALLOW_RUN_AS_ROOT=1",
          "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1",
          "mpirun",
          "-np",
          std::to_string(ranks),
          "--oversubscribe"};
}

}  // namespace neuroevo::test
