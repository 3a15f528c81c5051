#pragma once
// The plug-in registry: named tasks, algorithms and policy kinds, each task and algorithm with a parameter schema.
// Built-in plug-ins register themselves with NEUROEVO_REGISTER at static-initialisation time; run-time plug-ins
// register through their entry point (plugin.hpp). This is the only global mutable state in neuroevo.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/algorithm.hpp"
#include "neuroevo/params.hpp"
#include "neuroevo/policy.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

struct TaskEntry {
  std::string name;
  std::string summary;
  ParamSchema schema;
  std::function<std::unique_ptr<Task>(const Params&)> create;
  std::string origin;  // "built-in" or the plug-in's file
};

struct AlgorithmEntry {
  std::string name;
  std::string summary;
  ParamSchema schema;
  std::function<std::unique_ptr<Algorithm>(const Params&)> create;
  std::string origin;
};

struct PolicyKindEntry {
  std::string kind;
  std::function<std::unique_ptr<Policy>(const nlohmann::json&)> load;
  std::string origin;
};

class Registry {
 public:
  static Registry& global();

  // Each throws UsageError if the name is taken.
  void add_task(TaskEntry entry);
  void add_algorithm(AlgorithmEntry entry);
  void add_policy_kind(PolicyKindEntry entry);

  // Each throws UsageError naming the known entries when `name` is not registered.
  const TaskEntry& task(std::string_view name) const;
  const AlgorithmEntry& algorithm(std::string_view name) const;
  std::unique_ptr<Policy> load_policy(const nlohmann::json& j) const;

  const std::map<std::string, TaskEntry, std::less<>>& tasks() const { return tasks_; }
  const std::map<std::string, AlgorithmEntry, std::less<>>& algorithms() const { return algorithms_; }

  // Origin recorded for entries added from now on (set while a plug-in registers).
  void set_origin(std::string origin) { origin_ = std::move(origin); }
  const std::string& origin() const { return origin_; }

 private:
  std::map<std::string, TaskEntry, std::less<>> tasks_;
  std::map<std::string, AlgorithmEntry, std::less<>> algorithms_;
  std::map<std::string, PolicyKindEntry, std::less<>> policy_kinds_;
  std::string origin_ = "built-in";
};

}  // namespace neuroevo

#define NEUROEVO_CONCAT_INNER(a, b) a##b
#define NEUROEVO_CONCAT(a, b) NEUROEVO_CONCAT_INNER(a, b)
// Registers a built-in: `fn` is a function `void fn(neuroevo::Registry&)`, called once at start-up.
#define NEUROEVO_REGISTER(fn)                                                                                          \
  namespace {                                                                                                          \
  [[maybe_unused]] const bool NEUROEVO_CONCAT(neuroevo_registered_, __LINE__) = ((fn)(::neuroevo::Registry::global()), \
                                                                                 true);                                \
  }
