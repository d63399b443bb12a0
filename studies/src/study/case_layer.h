#pragma once
/// \file case_layer.h
/// The override layer of a generated run — a sweep case, or a tuning case with its design — built
/// key by key as a typed TOML table: a run key ("controller.V", "step_s") is set at its dotted
/// path, and a "filterN.<key>" value is kept aside and merged into a copy of a resolved run's
/// filter chain (a `filters` array of tables), since a layer's `filters` list replaces the lower
/// ones whole. No value is written as text and parsed again.

#include <toml++/toml.h>

#include <cstddef>
#include <map>
#include <string>

#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

class CaseLayer {
 public:
  /// `location` and `context` name the table the keys come from in messages, `what` the keys
  /// ("grid and random keys") and `owner` what they belong to ("the sweep").
  CaseLayer(std::string location, std::string context, std::string what, std::string owner)
      : location_(std::move(location)),
        context_(std::move(context)),
        what_(std::move(what)),
        owner_(std::move(owner)) {}

  /// Sets `value` at the run key `key` ("controller.V", "filter2.tau_s", "step_s"). Throws
  /// ConfigError for an empty part, a key set twice or a filter's type.
  void set(const std::string& key, const toml::node& value);

  /// `run`'s filter chain (the parameters it sets, its file paths resolved) with the filterN
  /// values of this layer in it, as the table { filters = [...] }.
  toml::table filter_chain(const RunConfig& run) const;

  /// Whether a filterN.<key> was set (the layer then needs a run's filter chain).
  bool sets_filters() const { return !filters_.empty(); }
  /// The keys set outside the filter chain.
  toml::table take() { return std::move(table_); }

 private:
  [[noreturn]] void refuse(const std::string& key, const std::string& why) const;

  std::string location_, context_, what_, owner_;
  toml::table table_;
  std::map<std::size_t, toml::table> filters_;  ///< per filter number, the keys set in it
};

/// Merges `from` into `into`: sub-tables key by key, a table of numbered entries ({ "2" = x })
/// into an array entry by entry (from 1), any other value replacing the one there
/// (a generated layer written into a run's table: tuned.toml, a falsification's worst.toml).
void merge_into(toml::table& into, const toml::table& from);

/// A gain schedule as its table { schedule, knots, values } (schedule_config.h).
toml::table schedule_table(const GainSchedule& s);

/// Sets a parameter value at `key` of a TOML table (a list of reals as an array).
void assign_param(toml::table& t, const std::string& key, const ParamValue& v);

}  // namespace vsclab::loader
