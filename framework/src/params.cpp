#include "neuroevo/params.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "neuroevo/errors.hpp"

namespace neuroevo {

std::string_view to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::String:
      return "string";
    case ParamType::Choice:
      return "choice";
    case ParamType::Map:
      return "map";
  }
  return "?";
}

std::string format_value(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>)
          return x;
        else
          return fmt::format("{}", x);  // shortest text that reads back to the same double
      },
      v);
}

std::string ParamSpec::range_text() const {
  if (type == ParamType::Choice) return fmt::format("{}", fmt::join(choices, "|"));
  if (!min && !max) return "";
  auto num = [this](double x) {
    return type == ParamType::Int ? fmt::format("{}", static_cast<std::int64_t>(x)) : fmt::format("{}", x);
  };
  return fmt::format("[{}, {}]", min ? num(*min) : "-inf", max ? num(*max) : "inf");
}

ParamSpec& ParamSchema::add(ParamSpec spec) {
  if (find(spec.key) != nullptr) throw std::logic_error("duplicate parameter " + spec.key);
  specs_.push_back(std::move(spec));
  return specs_.back();
}

ParamSchema& ParamSchema::add_bool(std::string key, bool def, std::string doc) {
  add({std::move(key), ParamType::Bool, def, {}, {}, {}, std::move(doc)});
  return *this;
}

ParamSchema& ParamSchema::add_int(std::string key, std::int64_t def, std::int64_t min, std::int64_t max,
                                  std::string doc) {
  add({std::move(key), ParamType::Int, def, static_cast<double>(min), static_cast<double>(max), {}, std::move(doc)});
  return *this;
}

ParamSchema& ParamSchema::add_double(std::string key, double def, double min, double max, std::string doc) {
  add({std::move(key), ParamType::Double, def, min, max, {}, std::move(doc)});
  return *this;
}

ParamSchema& ParamSchema::add_string(std::string key, std::string def, std::string doc) {
  add({std::move(key), ParamType::String, std::move(def), {}, {}, {}, std::move(doc)});
  return *this;
}

ParamSchema& ParamSchema::add_choice(std::string key, std::string def, std::vector<std::string> choices,
                                     std::string doc) {
  add({std::move(key), ParamType::Choice, std::move(def), {}, {}, std::move(choices), std::move(doc)});
  return *this;
}

ParamSchema& ParamSchema::add_map(std::string key, std::string doc) {
  add({std::move(key), ParamType::Map, std::string("{}"), {}, {}, {}, std::move(doc)});
  return *this;
}

ParamSchema& ParamSchema::set_default(std::string_view key, ParamValue def) {
  for (auto& s : specs_) {
    if (s.key == key) {
      s.default_value = std::move(def);
      return *this;
    }
  }
  throw std::logic_error("set_default: no parameter " + std::string(key));
}

const ParamSpec* ParamSchema::find(std::string_view key) const {
  for (const auto& s : specs_)
    if (s.key == key) return &s;
  return nullptr;
}

namespace {

// Parses a scalar as YAML would (so "1e-3", "0x10", "yes" behave as in the file).
template <typename T>
bool parse_scalar(const std::string& text, T& out) {
  try {
    YAML::Node n = YAML::Load(text);
    if (!n.IsScalar()) return false;
    out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

ParamValue convert(const ParamSpec& spec, const GivenValue& given, std::string_view owner) {
  const std::string key = fmt::format("{} key '{}'", owner, spec.key);
  auto fail = [&](const std::string& expected) -> ParamValue {
    throw ConfigError(given.where, key, fmt::format("expected {}, got '{}'", expected, given.text));
  };
  auto check_range = [&](double x) {
    if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max))
      throw ConfigError(given.where, key, fmt::format("value {} is out of range {}", given.text, spec.range_text()));
  };
  if (given.structured && spec.type != ParamType::Map) return fail("a single value");
  switch (spec.type) {
    case ParamType::Bool: {
      bool b = false;
      if (!parse_scalar(given.text, b)) return fail("true or false");
      return b;
    }
    case ParamType::Int: {
      double d = 0;
      if (!parse_scalar(given.text, d) || !std::isfinite(d) || std::floor(d) != d ||
          std::abs(d) > static_cast<double>(std::numeric_limits<std::int64_t>::max()) / 2.0)
        return fail("an integer");
      check_range(d);
      std::int64_t i = 0;
      if (!parse_scalar(given.text, i)) i = static_cast<std::int64_t>(d);
      return i;
    }
    case ParamType::Double: {
      double d = 0;
      if (!parse_scalar(given.text, d) || !std::isfinite(d)) return fail("a number");
      check_range(d);
      return d;
    }
    case ParamType::String:
      return given.text;
    case ParamType::Choice: {
      for (const auto& c : spec.choices)
        if (c == given.text) return c;
      return fail(fmt::format("one of {}", spec.range_text()));
    }
    case ParamType::Map: {
      try {
        const YAML::Node n = YAML::Load(given.text);
        if (n.IsMap()) return given.text;
        if (n.IsNull()) return std::string("{}");
      } catch (const YAML::Exception&) {
      }
      return fail("a map of key: value");
    }
  }
  return fail("a value");
}

}  // namespace

Params ParamSchema::resolve(const GivenValues& given, std::string_view owner) const {
  for (const auto& [key, value] : given) {
    if (find(key) == nullptr) {
      std::vector<std::string> known;
      for (const auto& s : specs_) known.push_back(s.key);
      throw ConfigError(value.where, fmt::format("{} key '{}'", owner, key),
                        fmt::format("unknown key (known keys: {})",
                                    known.empty() ? std::string("none") : fmt::format("{}", fmt::join(known, ", "))));
    }
  }
  Params p;
  for (const auto& spec : specs_) {
    auto it = given.find(spec.key);
    if (it == given.end()) {
      p.values_.emplace(spec.key, spec.default_value);
      p.defaulted_.insert(spec.key);
    } else {
      p.values_.emplace(spec.key, convert(spec, it->second, owner));
    }
  }
  return p;
}

const ParamValue& Params::at(std::string_view key) const {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("no parameter " + std::string(key));
  return it->second;
}

void Params::set(std::string_view key, ParamValue value) {
  auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("Params::set: no parameter " + std::string(key));
  ParamValue& slot = it->second;
  if (slot.index() != value.index()) throw std::logic_error("Params::set: wrong type for " + std::string(key));
  slot = std::move(value);
  defaulted_.erase(std::string(key));
}

bool Params::get_bool(std::string_view key) const {
  return std::get<bool>(at(key));
}
std::int64_t Params::get_int(std::string_view key) const {
  return std::get<std::int64_t>(at(key));
}
double Params::get_double(std::string_view key) const {
  return std::get<double>(at(key));
}
const std::string& Params::get_string(std::string_view key) const {
  return std::get<std::string>(at(key));
}

nlohmann::json Params::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& entry : values_) std::visit([&](const auto& x) { j[entry.first] = x; }, entry.second);
  return j;
}

Params ParamSchema::defaults() const {
  return resolve({}, "defaults");
}

}  // namespace neuroevo
