#include "study/toml_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vsclab/core/error.h"
#include "vsclab/core/metrics.h"

namespace vsclab::loader {

std::string join(const std::vector<std::string>& xs) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i];
  return out;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  const std::string near = nearest_name(name, known);
  return near.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", near);
}

bool safe_file_name(const std::string& s) {
  return !s.empty() && s.find_first_of("/\\ \t.") == std::string::npos;
}

std::string node_text(const toml::node& n) {
  if (const auto* s = n.as_string()) return to_string(ParamValue(s->get()));
  if (const auto* b = n.as_boolean()) return to_string(ParamValue(b->get()));
  if (const auto* i = n.as_integer()) return to_string(ParamValue(std::int64_t{i->get()}));
  if (const auto* d = n.as_floating_point()) return to_string(ParamValue(d->get()));
  std::ostringstream os;
  n.visit([&](auto&& v) {
    if constexpr (toml::is_table<decltype(v)>)
      os << "{...}";
    else
      os << v;
  });
  return os.str();
}

std::string integer_note(const toml::node& n) {
  if (const auto* d = n.as_floating_point()) {
    const double v = d->get();
    if (std::isfinite(v) && std::floor(v) == v && std::fabs(v) < 9.0e15)
      return fmt::format("; {:.1f} is a float (an integer is written without a decimal point: {})",
                         v, static_cast<std::int64_t>(v));
    return fmt::format("; {} is a float", node_text(n));
  }
  if (n.is_string()) return "; it is a string";
  return "";
}

ParamValue to_param(const toml::node& n, const std::string& loc, const std::string& context,
                    const std::string& key) {
  if (auto v = n.as_integer()) return std::int64_t{v->get()};
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_boolean()) return v->get();
  if (auto v = n.as_string()) return v->get();
  if (auto a = n.as_array()) {
    std::vector<double> xs;
    for (const auto& e : *a) {
      if (auto i = e.as_integer())
        xs.push_back(static_cast<double>(i->get()));
      else if (auto d = e.as_floating_point())
        xs.push_back(d->get());
      else
        throw ConfigError(fmt::format("{}: {}: {} = {} must be a list of numbers", loc, context,
                                      key, node_text(n)));
    }
    return xs;
  }
  throw ConfigError(fmt::format(
      "{}: {}: {} = {} must be a number, a string, true or false, or a list of numbers (a table or "
      "a date is no parameter value)",
      loc, context, key, node_text(n)));
}

void unknown_key(const std::string& loc, const std::string& context, const std::string& key,
                 const std::vector<std::string>& known) {
  throw ConfigError(fmt::format("{}: {}: unknown key \"{}\"{}; allowed keys: {}", loc, context, key,
                                did_you_mean(key, known), join(known)));
}

void check_keys(const Layer& l, const toml::table& t, const std::string& context,
                const std::vector<std::string>& allowed) {
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      unknown_key(l.where(k.source()), context, key, allowed);
  }
}

void require_metric(const MetricSet& known, const std::string& m, const std::string& loc,
                    const std::string& context, const std::string& key, std::string_view what) {
  if (known.find(m)) return;
  std::vector<std::string> all;
  for (const auto& d : known.metrics()) all.push_back(d.name);
  std::string plants;
  for (const auto& [type, names] : known.plant_metrics())
    if (!names.empty()) plants += fmt::format("; metrics of the plant {}: {}", type, join(names));
  throw ConfigError(
      fmt::format("{}: {}: {} = \"{}\" is not a metric of {}{}; generic metrics: {}{}", loc,
                  context, key, m, what, did_you_mean(m, all), join(metric_names()), plants));
}

std::string TableReader::loc(const toml::node* n) const {
  return layer_.where(n ? n->source() : table_.source());
}

void TableReader::missing(std::string_view key) const {
  throw ConfigError(
      fmt::format("{}: {}: missing required key \"{}\"", loc(nullptr), context_, key));
}

std::string TableReader::str(std::string_view key, bool required, std::string def) const {
  const toml::node* n = node(key);
  if (!n) {
    if (required) missing(key);
    return def;
  }
  if (!n->is_string())
    throw ConfigError(
        fmt::format("{}: {}: {} = {} must be a string", loc(n), context_, key, node_text(*n)));
  return n->as_string()->get();
}

std::string TableReader::file_name(std::string_view key, std::string_view what) const {
  std::string name = str(key, true);
  if (!safe_file_name(name))
    throw ConfigError(
        fmt::format("{}: {}: {} = \"{}\" must be non-empty without '/', '\\', '.' or spaces ({})",
                    loc(node(key)), context_, key, name, what));
  return name;
}

std::vector<std::string> TableReader::strs(std::string_view key, bool required) const {
  const toml::node* n = node(key);
  if (!n) {
    if (required) missing(key);
    return {};
  }
  const auto not_strings = [&] {
    return ConfigError(fmt::format("{}: {}: {} = {} must be a list of strings", loc(n), context_,
                                   key, node_text(*n)));
  };
  if (!n->is_array()) throw not_strings();
  std::vector<std::string> out;
  for (const auto& e : *n->as_array()) {
    if (!e.is_string()) throw not_strings();
    out.push_back(e.as_string()->get());
  }
  return out;
}

std::int64_t TableReader::whole(std::string_view key, std::int64_t def, std::int64_t lo,
                                std::int64_t hi) const {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->as_integer() || n->as_integer()->get() < lo || n->as_integer()->get() > hi)
    throw ConfigError(fmt::format("{}: {}: {} = {} must be an integer in [{}, {}]{}", loc(n),
                                  context_, key, node_text(*n), lo, hi, integer_note(*n)));
  return n->as_integer()->get();
}

double TableReader::num(std::string_view key, double def, Range r) const {
  const toml::node* n = node(key);
  if (!n) return def;
  double v;
  if (auto d = n->as_floating_point())
    v = d->get();
  else if (auto i = n->as_integer())
    v = static_cast<double>(i->get());
  else
    throw ConfigError(
        fmt::format("{}: {}: {} = {} must be a number", loc(n), context_, key, node_text(*n)));
  if (!r.contains(v))
    throw ConfigError(fmt::format("{}: {}: {} = {} must be {}", loc(n), context_, key,
                                  node_text(*n), r.describe()));
  return v;
}

std::vector<double> TableReader::pair(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) return {};
  std::vector<double> out;
  if (n->is_array())
    for (const auto& e : *n->as_array()) {
      if (auto d = e.as_floating_point())
        out.push_back(d->get());
      else if (auto i = e.as_integer())
        out.push_back(static_cast<double>(i->get()));
    }
  if (out.size() != 2 || !(out[0] < out[1]) || !std::isfinite(out[0]) || !std::isfinite(out[1]))
    throw ConfigError(fmt::format("{}: {}: {} = {} must be [min, max] with min < max", loc(n),
                                  context_, key, node_text(*n)));
  return out;
}

bool TableReader::flag(std::string_view key, bool def) const {
  const toml::node* n = node(key);
  if (!n) return def;
  if (!n->is_boolean())
    throw ConfigError(
        fmt::format("{}: {}: {} = {} must be true or false", loc(n), context_, key, node_text(*n)));
  return n->as_boolean()->get();
}

}  // namespace vsclab::loader
