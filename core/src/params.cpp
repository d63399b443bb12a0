#include "vsclab/core/params.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace vsclab {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const auto ca = static_cast<unsigned char>(a[i - 1]),
                 cb = static_cast<unsigned char>(b[j - 1]);
      const std::size_t sub = prev[j - 1] + (std::tolower(ca) == std::tolower(cb) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

void throw_rule_violation(std::string_view component, const ParamRule& rule,
                          const ParamMap& values) {
  auto value_of = [&](const std::string& key) {
    const auto it = values.find(key);
    return it == values.end() ? std::string("?") : to_string(it->second);
  };
  std::string others;
  for (std::size_t i = 1; i < rule.keys.size(); ++i)
    others += fmt::format("{}{} = {}", i > 1 ? ", " : "", rule.keys[i], value_of(rule.keys[i]));
  const std::string& key = rule.keys.at(0);
  throw ParamError(
      std::string(component), key, value_of(key),
      fmt::format("must satisfy {}{}", rule.text, others.empty() ? "" : " (" + others + ")"));
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v) && !allow_infinite) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  std::string s;
  if (lo_inf && hi_inf)
    s = "finite";
  else if (hi_inf)
    s = fmt::format("{} {}", lo_open ? ">" : ">=", number(lo));
  else if (lo_inf)
    s = fmt::format("{} {}", hi_open ? "<" : "<=", number(hi));
  else
    s = fmt::format("in {}{}, {}{}", lo_open ? "(" : "[", number(lo), number(hi),
                    hi_open ? ")" : "]");
  if (allow_infinite)
    s += lo_inf && hi_inf ? " or ±inf" : hi_inf ? " (inf allowed)" : " (-inf allowed)";
  return s;
}

std::string to_string(const ParamValue& v) {
  struct V {
    std::string operator()(double d) const { return number(d); }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return fmt::format("\"{}\"", s); }
    std::string operator()(const std::vector<double>& xs) const {
      std::string out = "[";
      for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + number(xs[i]);
      return out + "]";
    }
  };
  return std::visit(V{}, v);
}

std::string to_string(ParamType t) {
  switch (t) {
    case ParamType::Real:
      return "real";
    case ParamType::Integer:
      return "integer";
    case ParamType::Bool:
      return "boolean";
    case ParamType::Choice:
      return "string";
    case ParamType::RealList:
      return "list of reals";
    case ParamType::Path:
      return "file path";
  }
  return "?";
}

std::string ParamSpec::type_name() const { return to_string(type); }

std::string ParamSpec::rule() const {
  const std::string unit_note = (unit.empty() || unit == "-") ? "" : fmt::format(" ({})", unit);
  switch (type) {
    case ParamType::Real:
    case ParamType::Integer: {
      const std::string kind = type == ParamType::Integer ? "an integer " : "";
      const std::string r = range.describe();
      return r == "finite" ? fmt::format("must be a finite {}number{}", kind, unit_note)
                           : fmt::format("must be {}{}{}", kind, r, unit_note);
    }
    case ParamType::Bool:
      return "must be true or false";
    case ParamType::Path:
      return "must be a file path (relative to the study file's folder)";
    case ParamType::Choice: {
      std::string list;
      for (std::size_t i = 0; i < choices.size(); ++i) list += (i ? ", " : "") + choices[i];
      return "must be one of: " + list;
    }
    case ParamType::RealList: {
      std::string size;
      if (max_size == std::numeric_limits<std::size_t>::max())
        size = fmt::format("at least {}", min_size);
      else if (min_size == max_size)
        size = fmt::format("exactly {}", min_size);
      else
        size = fmt::format("{} to {}", min_size, max_size);
      return fmt::format("must be a list of {} numbers, each {}{}", size, range.describe(),
                         unit_note);
    }
  }
  return "";
}

ParamValue ParamSpec::coerce(const ParamValue& v, std::string_view component) const {
  auto fail = [&](const std::string& why) -> ParamError {
    return ParamError(std::string(component), name, to_string(v), why);
  };
  auto wrong_type = [&] {
    return fail(fmt::format("has the wrong type: expected {}; {}", type_name(), rule()));
  };
  switch (type) {
    case ParamType::Real: {
      double d;
      if (auto* p = std::get_if<double>(&v))
        d = *p;
      else if (auto* i = std::get_if<std::int64_t>(&v))
        d = static_cast<double>(*i);
      else
        throw wrong_type();
      if (!range.contains(d)) throw fail(rule());
      return d;
    }
    case ParamType::Integer: {
      std::int64_t i;
      if (auto* p = std::get_if<std::int64_t>(&v))
        i = *p;
      else if (auto* d = std::get_if<double>(&v);
               d && std::isfinite(*d) && std::floor(*d) == *d && std::fabs(*d) < 9.0e15)
        i = static_cast<std::int64_t>(*d);
      else
        throw wrong_type();
      if (!range.contains(static_cast<double>(i))) throw fail(rule());
      return i;
    }
    case ParamType::Bool:
      if (!std::holds_alternative<bool>(v)) throw wrong_type();
      return v;
    case ParamType::Path:
      if (!std::holds_alternative<std::string>(v)) throw wrong_type();
      return v;
    case ParamType::Choice: {
      auto* s = std::get_if<std::string>(&v);
      if (!s) throw wrong_type();
      if (std::find(choices.begin(), choices.end(), *s) == choices.end()) {
        const std::string near = nearest_name(*s, choices);
        throw fail(rule() + (near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near)));
      }
      return v;
    }
    case ParamType::RealList: {
      std::vector<double> xs;
      if (auto* p = std::get_if<std::vector<double>>(&v))
        xs = *p;
      else if (auto* d = std::get_if<double>(&v))
        xs = {*d};
      else if (auto* i = std::get_if<std::int64_t>(&v))
        xs = {static_cast<double>(*i)};
      else
        throw wrong_type();
      if (xs.size() < min_size || xs.size() > max_size) throw fail(rule());
      for (double x : xs)
        if (!range.contains(x)) throw fail(rule());
      return xs;
    }
  }
  throw wrong_type();
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_d) best_d = d, best = c;
  }
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  return best_d <= limit ? best : std::string();
}

void throw_unknown_key(std::string_view component, std::string_view key,
                       const std::vector<ParamSpec>& specs) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  const std::string near = nearest_name(key, names);
  std::string known;
  for (std::size_t i = 0; i < names.size(); ++i) known += (i ? ", " : "") + names[i];
  throw ConfigError(fmt::format("{}: unknown parameter \"{}\"{}; known parameters: {}", component,
                                key,
                                near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near),
                                known.empty() ? "(none)" : known));
}

}  // namespace vsclab
