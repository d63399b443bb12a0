#include "study/schedule_config.h"

#include <fmt/format.h>

#include <cstdlib>

#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

std::string list_text(const std::vector<double>& xs) {
  std::string out;
  for (double x : xs) out += fmt::format("{}{}", out.empty() ? "" : ", ", x);
  return "[" + out + "]";
}

double number(const toml::node& n, const std::string& loc, const std::string& context,
              const std::string& what) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* d = n.as_floating_point()) return d->get();
  throw ConfigError(
      fmt::format("{}: {}: {} = {} must be a number", loc, context, what, node_text(n)));
}

/// The value `v` for entry `what` of the parameter `spec`, refused outside its range.
double checked_value(const ParamSpec& spec, const std::string& component, double v,
                     const std::string& loc, const std::string& context, const std::string& what) {
  try {
    (void)spec.coerce(ParamValue(v), component);
  } catch (const ParamError& e) {
    throw ConfigError(fmt::format("{}: {}: {} = {} {}", loc, context, what, v, e.rule()));
  }
  return v;
}

}  // namespace

void read_schedule(const Layer& l, const toml::table& t, const ParamSpec& spec,
                   const std::string& component, const std::string& context, GainSchedule& into) {
  const std::string& key = spec.name;
  into.parameter = key;
  check_keys(l, t, fmt::format("{}: the schedule of {}", context, key),
             {"schedule", "knots", "values"});
  if (const toml::node* n = t.get("schedule")) {
    if (!n->is_string())
      throw ConfigError(
          fmt::format("{}: {}: {}.schedule = {} must be a string (the signal: time, "
                      "reference, or one the plant declares)",
                      l.where(*n), context, key, node_text(*n)));
    into.signal = n->as_string()->get();
  }
  if (const toml::node* n = t.get("knots")) {
    const toml::array* a = n->as_array();
    if (!a)
      throw ConfigError(fmt::format("{}: {}: {}.knots = {} must be a list of numbers", l.where(*n),
                                    context, key, node_text(*n)));
    into.knots.clear();
    for (const toml::node& e : *a)
      into.knots.push_back(
          number(e, l.where(e), context, fmt::format("{}.knots[{}]", key, into.knots.size() + 1)));
  }
  if (const toml::node* n = t.get("values")) {
    if (const toml::array* a = n->as_array()) {
      into.values.clear();
      for (const toml::node& e : *a) {
        const std::string what = fmt::format("{}.values[{}]", key, into.values.size() + 1);
        into.values.push_back(checked_value(spec, component, number(e, l.where(e), context, what),
                                            l.where(e), context, what));
      }
    } else if (const toml::table* single = n->as_table()) {
      for (auto&& [k, e] : *single) {
        const std::string loc = l.where(e);
        const std::string entry(k.str());  // strtoul's `end` points into it
        char* end = nullptr;
        const unsigned long i = std::strtoul(entry.c_str(), &end, 10);
        if (entry.empty() || *end != '\0' || i < 1 || i > into.values.size())
          throw ConfigError(fmt::format(
              "{}: {}: {}.values.{}: the schedule has {} value(s), numbered from 1 (the run key "
              "is <component>.{}.values.<i>)",
              loc, context, key, k.str(), into.values.size(), key));
        const std::string what = fmt::format("{}.values[{}]", key, i);
        into.values[i - 1] =
            checked_value(spec, component, number(e, loc, context, what), loc, context, what);
      }
    } else {
      throw ConfigError(fmt::format("{}: {}: {}.values = {} must be a list of numbers", l.where(*n),
                                    context, key, node_text(*n)));
    }
  }
}

void finish_schedules(ComponentConfig& c, const std::string& context) {
  for (const auto& [key, s] : c.schedules) {
    const std::string loc = c.locations.count(key) ? c.locations.at(key) : c.table_location;
    if (s.signal.empty())
      throw ConfigError(
          fmt::format("{}: {}: the schedule of {} names no signal: add schedule = "
                      "\"<signal>\" (time, reference, or one the plant declares)",
                      loc, context, key));
    if (const std::string p = s.problem(); !p.empty())
      throw ConfigError(fmt::format("{}: {}: the schedule of {}: {}", loc, context, key, p));
    c.effective[key] = schedule_text(s);
    for (std::size_t i = 0; i < s.values.size(); ++i)
      c.effective[fmt::format("{}.values.{}", key, i + 1)] = s.values[i];
  }
}

std::string schedule_text(const GainSchedule& s) {
  return fmt::format("schedule on {}: knots {}, values {}", s.signal, list_text(s.knots),
                     list_text(s.values));
}

}  // namespace vsclab::loader
