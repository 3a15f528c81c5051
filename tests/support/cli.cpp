#include "support/cli.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>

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

nlohmann::json read_json_file(const std::filesystem::path& file) {
  return nlohmann::json::parse(slurp(file));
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

CliResult run_cli(const std::vector<std::string>& args, const std::string& input, const std::vector<std::string>& env) {
  TempDir io;
  const auto in = io.write("stdin", input);
  std::string cmd = "env";
  for (const auto& e : env) cmd += " " + quote(e);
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

}  // namespace neuroevo::test
