#pragma once
// The two kinds of failure the command line distinguishes (docs/design.md §2 exit codes):
//  - UsageError: the user gave something wrong (config key, value, file, plug-in, checkpoint): exit code 2;
//  - anything else thrown at run time: exit code 1.
#include <stdexcept>
#include <string>

namespace neuroevo {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A bad value in a config: names where it came from ("configs/x.yaml:12" or "--set"), the key and what was wrong.
class ConfigError : public UsageError {
 public:
  ConfigError(const std::string& where, const std::string& key, const std::string& what)
      : UsageError(where + ": " + key + ": " + what) {}
};

}  // namespace neuroevo
