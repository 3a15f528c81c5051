#pragma once
// Settings declared once (SharpNEAT's validated settings records): each parameter's key, default, range and doc are
// bound to the member of a settings struct it fills, in one line:
//
//     struct LineSettings { double step; int max_steps; };
//     neuroevo::SettingsSchema<LineSettings> s;
//     s.real("step", &LineSettings::step, 0.5, 0.01, 10.0, "Distance moved per decision.")
//      .integer("max_steps", &LineSettings::max_steps, 30, 1, 10000, "Decisions per episode at most.");
//     LineSettings ls = s.bind(params);   // params resolved against s.params()
//
// A member of a nested struct is named by a path: neuroevo::member(&Settings::rates, &Rates::p_md). `finish` adds
// a step run after binding, for what one key fills in several places and for checks across keys (throw UsageError).
// The untyped ParamSchema (s.params()) is what the registry, `describe` and config validation use.
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "neuroevo/params.hpp"

namespace neuroevo {

// A path of member pointers, applied left to right: member(&A::b, &B::c)(a) is a.b.c.
template <class... M>
auto member(M... path) {
  return [=](auto& object) -> auto& {
    return (object.*....*path);
  };
}

template <class S>
class SettingsSchema {
 public:
  template <class Field>
  SettingsSchema& flag(std::string key, Field field, bool def, std::string doc) {
    schema_.add_bool(key, def, std::move(doc));
    return bind_as(std::move(key), field, [](const Params& p, const std::string& k) { return p.get_bool(k); });
  }

  template <class Field>
  SettingsSchema& integer(std::string key, Field field, std::int64_t def, std::int64_t min, std::int64_t max,
                          std::string doc) {
    schema_.add_int(key, def, min, max, std::move(doc));
    return bind_as(std::move(key), field, [](const Params& p, const std::string& k) { return p.get_int(k); });
  }

  template <class Field>
  SettingsSchema& real(std::string key, Field field, double def, double min, double max, std::string doc) {
    schema_.add_double(key, def, min, max, std::move(doc));
    return bind_as(std::move(key), field, [](const Params& p, const std::string& k) { return p.get_double(k); });
  }

  template <class Field>
  SettingsSchema& text(std::string key, Field field, std::string def, std::string doc) {
    schema_.add_string(key, std::move(def), std::move(doc));
    return bind_as(std::move(key), field, [](const Params& p, const std::string& k) { return p.get_string(k); });
  }

  // A YAML map, bound as its flow text (a std::string member).
  template <class Field>
  SettingsSchema& map(std::string key, Field field, std::string doc) {
    schema_.add_map(key, std::move(doc));
    return bind_as(std::move(key), field, [](const Params& p, const std::string& k) { return p.get_string(k); });
  }

  // A choice among named values of any type (an enum): `options` pairs each name with its value.
  template <class Field, class E>
  SettingsSchema& choice(std::string key, Field field, const std::string& def,
                         std::vector<std::pair<std::string, E>> options, std::string doc) {
    std::vector<std::string> names;
    names.reserve(options.size());
    for (const auto& o : options) names.push_back(o.first);
    schema_.add_choice(key, def, std::move(names), std::move(doc));
    setters_.push_back([key = std::move(key), field, options = std::move(options)](S& s, const Params& p) {
      const std::string& name = p.get_string(key);
      for (const auto& [n, value] : options)
        if (n == name) std::invoke(field, s) = value;
    });
    return *this;
  }

  // Changes the default of a declared key (a variant sharing its parent's settings, e.g. acrobot_generalization).
  SettingsSchema& set_default(std::string_view key, ParamValue def) {
    schema_.set_default(key, std::move(def));
    return *this;
  }

  SettingsSchema& finish(std::function<void(S&)> step) {
    finish_.push_back(std::move(step));
    return *this;
  }

  const ParamSchema& params() const { return schema_; }

  // `p` must have been resolved against params().
  S bind(const Params& p) const {
    S s{};
    for (const auto& set : setters_) set(s, p);
    for (const auto& step : finish_) step(s);
    return s;
  }
  S defaults() const { return bind(schema_.defaults()); }

 private:
  template <class Field, class Get>
  SettingsSchema& bind_as(std::string key, Field field, Get get) {
    setters_.push_back([key = std::move(key), field, get](S& s, const Params& p) {
      auto& target = std::invoke(field, s);
      target = static_cast<std::remove_reference_t<decltype(target)>>(get(p, key));
    });
    return *this;
  }

  ParamSchema schema_;
  std::vector<std::function<void(S&, const Params&)>> setters_;
  std::vector<std::function<void(S&)>> finish_;
};

}  // namespace neuroevo
