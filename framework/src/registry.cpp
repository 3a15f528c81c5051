#include "neuroevo/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "neuroevo/errors.hpp"

namespace neuroevo {
namespace {

template <typename Map>
std::string known_names(const Map& m) {
  std::vector<std::string> names;
  names.reserve(m.size());
  for (const auto& [name, entry] : m) names.push_back(name);
  return names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "));
}

template <typename Map, typename Entry>
void add_entry(Map& m, const std::string& what, std::string name, Entry entry, const std::string& origin) {
  if (auto it = m.find(name); it != m.end())
    throw UsageError(
        fmt::format("{} '{}' from {} is already registered (by {})", what, name, origin, it->second.origin));
  entry.origin = origin;
  m.emplace(std::move(name), std::move(entry));
}

}  // namespace

Registry& Registry::global() {
  static Registry registry;
  return registry;
}

void Registry::add_task(TaskEntry entry) {
  std::string name = entry.name;
  add_entry(tasks_, "task", std::move(name), std::move(entry), origin_);
}

void Registry::add_algorithm(AlgorithmEntry entry) {
  std::string name = entry.name;
  add_entry(algorithms_, "algorithm", std::move(name), std::move(entry), origin_);
}

void Registry::add_policy_kind(PolicyKindEntry entry) {
  std::string kind = entry.kind;
  add_entry(policy_kinds_, "policy kind", std::move(kind), std::move(entry), origin_);
}

const TaskEntry& Registry::task(std::string_view name) const {
  auto it = tasks_.find(name);
  if (it == tasks_.end())
    throw UsageError(fmt::format("unknown task '{}' (registered tasks: {})", name, known_names(tasks_)));
  return it->second;
}

const AlgorithmEntry& Registry::algorithm(std::string_view name) const {
  auto it = algorithms_.find(name);
  if (it == algorithms_.end())
    throw UsageError(fmt::format("unknown algorithm '{}' (registered algorithms: {})", name, known_names(algorithms_)));
  return it->second;
}

std::unique_ptr<Policy> Registry::load_policy(const nlohmann::json& j) const {
  if (!j.is_object() || !j.contains("kind") || !j.at("kind").is_string())
    throw UsageError("policy JSON has no \"kind\" string");
  const auto kind = j.at("kind").get<std::string>();
  auto it = policy_kinds_.find(kind);
  if (it == policy_kinds_.end())
    throw UsageError(fmt::format("unknown policy kind '{}' (registered kinds: {})", kind, known_names(policy_kinds_)));
  try {
    return it->second.load(j);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(fmt::format("policy of kind '{}' is malformed: {}", kind, e.what()));
  }
}

}  // namespace neuroevo
