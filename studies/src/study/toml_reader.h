#pragma once
/// \file toml_reader.h
/// Reading typed values out of the TOML tables of a study file. Every error names where the
/// value is (from its Layer), the context (`run "r", plant (pantograph)`), the key, the value
/// and the rule.

#include <toml++/toml.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "study/layer.h"
#include "study/metric_set.h"
#include "vsclab/core/params.h"

namespace vsclab::loader {

/// "a, b, c".
std::string join(const std::vector<std::string>& xs);

/// ` (did you mean "<nearest>"?)` if a name of `known` is close to `name`, else "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

/// A node as it is shown in messages: strings quoted, numbers as parameters print them.
std::string node_text(const toml::node& n);

/// What a value refused as "must be an integer" is, when that is not plain from node_text:
/// "; 16.0 is a float (an integer is written without a decimal point: 16)" for a float, "; it
/// is a string" for a string, "" otherwise. Messages append it after their rule.
std::string integer_note(const toml::node& n);

/// A name that also names files (runs, sweeps, figures): non-empty, without '/', '\', '.' or
/// blanks.
bool safe_file_name(const std::string& s);

/// A TOML value as a parameter value, or a ConfigError naming where it is.
ParamValue to_param(const toml::node& n, const std::string& loc, const std::string& context,
                    const std::string& key);

/// Throws "<loc>: <context>: unknown key "<key>" (did you mean ...?); allowed keys: ...".
[[noreturn]] void unknown_key(const std::string& loc, const std::string& context,
                              const std::string& key, const std::vector<std::string>& known);

/// Throws unknown_key for the first key of `t` that is not in `allowed`.
void check_keys(const Layer& l, const toml::table& t, const std::string& context,
                const std::vector<std::string>& allowed);

/// Throws unless `m` names a metric of `known` (the metrics of the runs concerned, described as
/// `what`): "<loc>: <context>: <key> = "m" is not a metric of <what> (did you mean ...?);
/// generic metrics: ...; metrics of the plant <type>: ...".
void require_metric(const MetricSet& known, const std::string& m, const std::string& loc,
                    const std::string& context, const std::string& key, std::string_view what);

/// Typed reads of the keys of one table, errors at the key's location (or the table's, for a
/// missing key).
class TableReader {
 public:
  TableReader(const Layer& layer, const toml::table& table, std::string context)
      : layer_(layer), table_(table), context_(std::move(context)) {}

  const std::string& context() const { return context_; }
  /// Messages from now on name `context` (e.g. once a figure's name is known).
  void set_context(std::string context) { context_ = std::move(context); }

  const toml::node* node(std::string_view key) const { return table_.get(key); }
  /// The location of `n`, or of the table for a null `n`.
  std::string loc(const toml::node* n) const;

  std::string str(std::string_view key, bool required, std::string def = {}) const;
  /// The required string `key` that names files or a folder (`what` says which): non-empty,
  /// without '/', '\\', '.' or spaces (safe_file_name), else a ConfigError at the key.
  std::string file_name(std::string_view key, std::string_view what) const;
  std::vector<std::string> strs(std::string_view key, bool required) const;
  /// A number (an integer is taken as a real) inside `r`; `def` if absent.
  double num(std::string_view key, double def, Range r) const;
  /// An integer in [lo, hi]; `def` if absent (a float such as 16.0 is refused, and the message
  /// says it is a float).
  std::int64_t whole(std::string_view key, std::int64_t def, std::int64_t lo,
                     std::int64_t hi) const;
  /// [min, max] with min < max, both finite; empty if absent.
  std::vector<double> pair(std::string_view key) const;
  /// true or false; `def` if absent.
  bool flag(std::string_view key, bool def) const;

 private:
  [[noreturn]] void missing(std::string_view key) const;

  const Layer& layer_;
  const toml::table& table_;
  std::string context_;
};

}  // namespace vsclab::loader
