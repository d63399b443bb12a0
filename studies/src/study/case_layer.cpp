#include "study/case_layer.h"

#include <fmt/format.h>

#include <type_traits>
#include <variant>
#include <vector>

#include "study/dotted_key.h"
#include "study/run_key.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {

void assign_param(toml::table& t, const std::string& key, const ParamValue& v) {
  std::visit(
      [&](const auto& x) {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::vector<double>>) {
          toml::array a;
          for (double e : x) a.push_back(e);
          t.insert_or_assign(key, std::move(a));
        } else {
          t.insert_or_assign(key, x);
        }
      },
      v);
}

namespace {
/// Whether `t` sets single entries of `a` by number from 1 ({ "2" = 750.0 }: a schedule's
/// value set by the run key "controller.V.values.2", schedule_config.h).
bool numbers_entries_of(const toml::table& t, const toml::array& a) {
  for (auto&& [k, v] : t) {
    const std::string s(k.str());
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
    const unsigned long i = std::stoul(s);
    if (i < 1 || i > a.size()) return false;
  }
  return true;
}
}  // namespace

void merge_into(toml::table& into, const toml::table& from) {
  for (auto&& [k, v] : from) {
    toml::table* sub = into.get_as<toml::table>(k.str());
    toml::array* list = into.get_as<toml::array>(k.str());
    if (sub && v.is_table()) {
      merge_into(*sub, *v.as_table());
    } else if (list && v.is_table() && numbers_entries_of(*v.as_table(), *list)) {
      for (auto&& [i, e] : *v.as_table())
        list->replace(
            list->begin() + static_cast<std::ptrdiff_t>(std::stoul(std::string(i.str())) - 1), e);
    } else {
      into.insert_or_assign(k.str(), v);
    }
  }
}

toml::table schedule_table(const GainSchedule& s) {
  toml::array knots, values;
  for (double x : s.knots) knots.push_back(x);
  for (double x : s.values) values.push_back(x);
  toml::table t;
  t.insert("schedule", s.signal);
  t.insert("knots", std::move(knots));
  t.insert("values", std::move(values));
  return t;
}

void CaseLayer::set(const std::string& key, const toml::node& value) {
  std::vector<std::string> parts = dotted_key_parts(key);
  if (parts.empty()) refuse(key, "has an empty part");
  const std::size_t f = filter_of_key(key);
  if (f == 0) {
    if (!insert_at(table_, parts, value)) refuse(key, "conflicts with another key of " + owner_);
    return;
  }
  parts.erase(parts.begin());
  if (parts.front() == "type") refuse(key, "would change the type of the base run's filter");
  if (!insert_at(filters_[f], parts, value)) refuse(key, "conflicts with another key of " + owner_);
}

toml::table CaseLayer::filter_chain(const RunConfig& run) const {
  if (table_.contains("filters")) refuse("filters", "conflicts with the filterN keys of " + owner_);
  toml::array chain;
  for (std::size_t i = 0; i < run.filters.size(); ++i) {
    const ComponentConfig& f = run.filters[i];
    toml::table t;
    t.insert("type", f.type);
    for (const auto& [k, v] : f.params) assign_param(t, k, v);
    for (const auto& [k, s] : f.schedules) t.insert_or_assign(k, schedule_table(s));
    if (auto set = filters_.find(i + 1); set != filters_.end()) merge_into(t, set->second);
    chain.push_back(std::move(t));
  }
  toml::table out;
  out.insert("filters", std::move(chain));
  return out;
}

void CaseLayer::refuse(const std::string& key, const std::string& why) const {
  throw ConfigError(fmt::format("{}: {}: {} must be run keys such as \"controller.V\": \"{}\" {}",
                                location_, context_, what_, key, why));
}

}  // namespace vsclab::loader
