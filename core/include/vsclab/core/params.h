#pragma once
/// \file params.h
/// Parameter descriptions. Every component has a parameter struct with SI defaults and one
/// ParamSchema that describes each field (name, unit, allowed range, doc). Validation, config
/// loading, `vsclab describe` listings and the docs all come from that one description.
///
/// Example:
/// \code
///   struct LagParams {
///     double tau_s = 0.1;
///     static const ParamSchema<LagParams>& schema() {
///       static const auto s = ParamSchema<LagParams>("first_order_lag")
///           .real("tau_s", &LagParams::tau_s, "s", Range::positive(), "time constant");
///       return s;
///     }
///   };
/// \endcode

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "vsclab/core/error.h"

namespace vsclab {

/// Path: a file name, relative to the study file's folder when it comes from a study file (the
/// loader resolves it before the component sees it).
enum class ParamType { Real, Integer, Bool, Choice, RealList, Path };

/// A parameter value as it arrives from a config file or the command line.
using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

/// Parameter values by key, as given by a user (only the keys that were set).
using ParamMap = std::map<std::string, ParamValue, std::less<>>;

/// An interval on the real line, each end open or closed; non-finite values are refused unless
/// `allow_infinite` (e.g. saturation bounds). NaN is always refused.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool allow_infinite = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  Range with_infinite() const {
    Range r = *this;
    r.allow_infinite = true;
    return r;
  }

  bool contains(double v) const;
  /// "> 0", ">= 0", "in (0.5, 1)", "finite", ... used in messages and listings.
  std::string describe() const;
};

/// A rule that relates several fields of one parameter struct ("u_min < u_max"): checked by
/// ParamSchema::from_map() and validate() after each field's own rule, listed by `vsclab
/// describe`. A violation is reported on the first key, with the values of the others.
struct ParamRule {
  std::string text;               ///< the rule in words, e.g. "u_min < u_max"
  std::vector<std::string> keys;  ///< the fields it relates (at least one)
};

/// Throws the ParamError of a violated rule: "<component>: <key> = <value> must satisfy <text>
/// (<other key> = <value>, ...)", blaming keys[0]; `values` holds every field.
[[noreturn]] void throw_rule_violation(std::string_view component, const ParamRule& rule,
                                       const ParamMap& values);

/// The type-erased description of one parameter (what the registry and tools see).
struct ParamSpec {
  std::string name;
  std::string unit;  ///< SI unit, "" for dimensionless, "-" for non-numeric
  std::string doc;
  ParamType type = ParamType::Real;
  ParamValue default_value;
  Range range;                       ///< Real, Integer and each element of RealList
  std::vector<std::string> choices;  ///< Choice
  std::size_t min_size = 0;          ///< RealList
  std::size_t max_size = std::numeric_limits<std::size_t>::max();

  /// Converts `v` to this parameter's type (integers are accepted for reals) and checks its
  /// rule. Throws ParamError naming `component`, the key, the value and the rule.
  ParamValue coerce(const ParamValue& v, std::string_view component) const;
  /// The rule in words, e.g. "must be in (0.5, 1)" or "must be one of: euler, midpoint, rk4".
  std::string rule() const;
  std::string type_name() const;
};

std::string to_string(const ParamValue& v);
std::string to_string(ParamType t);

/// Nearest candidate by edit distance, or "" if none is reasonably close (for "did you mean").
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

/// Throws ConfigError for a key that is not in `specs`, suggesting the nearest known key.
[[noreturn]] void throw_unknown_key(std::string_view component, std::string_view key,
                                    const std::vector<ParamSpec>& specs);

/// The description of every field of a parameter struct P.
template <class P>
class ParamSchema {
 public:
  explicit ParamSchema(std::string component) : component_(std::move(component)) {}

  ParamSchema& real(const char* name, double P::*m, const char* unit, Range r, const char* doc) {
    return add(
        {name, unit, doc, ParamType::Real, P{}.*m, r, {}, 0, 0},
        [m](P& p, const ParamValue& v) { p.*m = std::get<double>(v); },
        [m](const P& p) { return ParamValue(p.*m); });
  }
  ParamSchema& integer(const char* name, std::int64_t P::*m, const char* unit, Range r,
                       const char* doc) {
    return add(
        {name, unit, doc, ParamType::Integer, P{}.*m, r, {}, 0, 0},
        [m](P& p, const ParamValue& v) { p.*m = std::get<std::int64_t>(v); },
        [m](const P& p) { return ParamValue(p.*m); });
  }
  ParamSchema& flag(const char* name, bool P::*m, const char* doc) {
    return add(
        {name, "-", doc, ParamType::Bool, P{}.*m, {}, {}, 0, 0},
        [m](P& p, const ParamValue& v) { p.*m = std::get<bool>(v); },
        [m](const P& p) { return ParamValue(p.*m); });
  }
  ParamSchema& choice(const char* name, std::string P::*m, std::vector<std::string> options,
                      const char* doc) {
    return add(
        {name, "-", doc, ParamType::Choice, P{}.*m, {}, std::move(options), 0, 0},
        [m](P& p, const ParamValue& v) { p.*m = std::get<std::string>(v); },
        [m](const P& p) { return ParamValue(p.*m); });
  }
  ParamSchema& path(const char* name, std::string P::*m, const char* doc) {
    return add(
        {name, "-", doc, ParamType::Path, P{}.*m, {}, {}, 0, 0},
        [m](P& p, const ParamValue& v) { p.*m = std::get<std::string>(v); },
        [m](const P& p) { return ParamValue(p.*m); });
  }
  ParamSchema& reals(const char* name, std::vector<double> P::*m, const char* unit, Range element,
                     std::size_t min_size, std::size_t max_size, const char* doc) {
    return add(
        {name, unit, doc, ParamType::RealList, P{}.*m, element, {}, min_size, max_size},
        [m](P& p, const ParamValue& v) { p.*m = std::get<std::vector<double>>(v); },
        [m](const P& p) { return ParamValue(p.*m); });
  }

  /// A cross-field rule: `holds(p)` must be true for every accepted struct (see ParamRule).
  ParamSchema& rule(const char* text, std::vector<std::string> keys,
                    std::function<bool(const P&)> holds) {
    rules_.push_back({text, std::move(keys)});
    holds_.push_back(std::move(holds));
    return *this;
  }

  const std::string& component() const { return component_; }
  const std::vector<ParamSpec>& specs() const { return specs_; }
  const std::vector<ParamRule>& rules() const { return rules_; }

  /// Defaults overridden by `values`; every value coerced and checked; unknown keys refused.
  P from_map(const ParamMap& values) const {
    P p{};
    for (const auto& [key, value] : values) {
      const std::size_t i = index_of(key);
      fields_[i].set(p, specs_[i].coerce(value, component_));
    }
    check_rules(p);
    return p;
  }
  /// Checks every field of a struct built in C++ (components call this in their constructor).
  void validate(const P& p) const {
    for (std::size_t i = 0; i < fields_.size(); ++i)
      specs_[i].coerce(fields_[i].get(p), component_);
    check_rules(p);
  }
  /// Every field's current value (effective parameters, e.g. echoed into summary.json).
  ParamMap to_map(const P& p) const {
    ParamMap out;
    for (std::size_t i = 0; i < fields_.size(); ++i) out.emplace(specs_[i].name, fields_[i].get(p));
    return out;
  }

 private:
  struct Field {
    std::function<void(P&, const ParamValue&)> set;
    std::function<ParamValue(const P&)> get;
  };
  ParamSchema& add(ParamSpec spec, std::function<void(P&, const ParamValue&)> set,
                   std::function<ParamValue(const P&)> get) {
    specs_.push_back(std::move(spec));
    fields_.push_back({std::move(set), std::move(get)});
    return *this;
  }
  void check_rules(const P& p) const {
    for (std::size_t i = 0; i < rules_.size(); ++i)
      if (!holds_[i](p)) throw_rule_violation(component_, rules_[i], to_map(p));
  }
  std::size_t index_of(std::string_view key) const {
    for (std::size_t i = 0; i < specs_.size(); ++i)
      if (specs_[i].name == key) return i;
    throw_unknown_key(component_, key, specs_);
  }

  std::string component_;
  std::vector<ParamSpec> specs_;
  std::vector<Field> fields_;
  std::vector<ParamRule> rules_;
  std::vector<std::function<bool(const P&)>> holds_;
};

}  // namespace vsclab
