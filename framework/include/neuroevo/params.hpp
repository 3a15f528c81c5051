#pragma once
// Parameter schemas: every task and algorithm declares its parameters (key, type, default, allowed range, one-line
// doc). The schema drives `neuroevo describe`, validates configs (unknown keys, wrong types and out-of-range values
// are errors naming where and which key) and fills in defaults, recording which keys fell back to them.
//
// Values are scalars, but for the map type: a YAML map (`kwargs: {render_mode: rgb_array}`) that a task hands on as
// keyword arguments (the Gymnasium bridge), kept as its YAML flow text.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace neuroevo {

enum class ParamType { Bool, Int, Double, String, Choice, Map };
std::string_view to_string(ParamType t);

// A Map value is held as its YAML flow text ("{a: 1, b: [2, 3]}").
using ParamValue = std::variant<bool, std::int64_t, double, std::string>;
std::string format_value(const ParamValue& v);

struct ParamSpec {
  std::string key;
  ParamType type = ParamType::Double;
  ParamValue default_value;
  std::optional<double> min;         // inclusive, numeric types only
  std::optional<double> max;         // inclusive, numeric types only
  std::vector<std::string> choices;  // Choice only
  std::string doc;

  std::string range_text() const;  // "[0, 1]", "any|all", "" when unbounded
};

// A value as given by the user, before it is checked against a schema.
struct GivenValue {
  std::string text;         // the scalar as written (a map or a list: its YAML flow text)
  std::string where;        // "configs/x.yaml:12" or "--set task.lc=1.0"
  bool structured = false;  // written as a map or a list, which only a Map key accepts
};
using GivenValues = std::map<std::string, GivenValue>;

class Params;

class ParamSchema {
 public:
  ParamSchema& add_bool(std::string key, bool def, std::string doc);
  ParamSchema& add_int(std::string key, std::int64_t def, std::int64_t min, std::int64_t max, std::string doc);
  ParamSchema& add_double(std::string key, double def, double min, double max, std::string doc);
  ParamSchema& add_string(std::string key, std::string def, std::string doc);
  ParamSchema& add_choice(std::string key, std::string def, std::vector<std::string> choices, std::string doc);
  // A YAML map (default: the empty map "{}"); given as a map in a file or as its flow text on the command line.
  ParamSchema& add_map(std::string key, std::string doc);
  // Changes the default of an existing key (a task variant that shares its parent's schema).
  ParamSchema& set_default(std::string_view key, ParamValue def);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(std::string_view key) const;

  // Checks `given` against the schema and fills in defaults. `owner` names the section in messages
  // ("task 'acrobot_swingup'"). Throws ConfigError naming where, key and what was expected.
  Params resolve(const GivenValues& given, std::string_view owner) const;
  Params defaults() const;

 private:
  ParamSpec& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

// Resolved, validated parameter values: every key of the schema has a value of the declared type.
class Params {
 public:
  bool get_bool(std::string_view key) const;
  std::int64_t get_int(std::string_view key) const;
  int get_int32(std::string_view key) const { return static_cast<int>(get_int(key)); }
  double get_double(std::string_view key) const;
  const std::string& get_string(std::string_view key) const;
  bool is_default(std::string_view key) const { return defaulted_.contains(std::string(key)); }
  // Sets a key the schema declared to a value of its type (a plan fixing a run's seed); it is no longer a default.
  void set(std::string_view key, ParamValue value);

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }
  nlohmann::json to_json() const;

 private:
  friend class ParamSchema;
  const ParamValue& at(std::string_view key) const;
  std::map<std::string, ParamValue, std::less<>> values_;
  std::set<std::string> defaulted_;
};

}  // namespace neuroevo
