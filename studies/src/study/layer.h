#pragma once
/// \file layer.h
/// A layer of a run's keys: one TOML table and the source it came from — a table of the study
/// file, a `--set` override or a sweep case. A run is resolved from its layers, lowest priority
/// first, and every key's location comes from the layer that set it.

#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace vsclab::loader {

struct Layer {
  const toml::table* table = nullptr;
  /// The study file's path, "--set KEY=VALUE", or a sweep case ("file:line:col (sweep ...)").
  std::string origin;
  bool from_file = false;  ///< true: a node's location is origin:line:col
  /// The folder a relative file path (a ParamType::Path parameter) set in this layer is
  /// resolved against: the study file's folder for its tables and its sweeps' cases, "" (the
  /// working directory) for `--set`.
  std::string path_base;

  /// "file:line:col" of a node of a file layer; the origin for the other layers.
  std::string where(const toml::source_region& source) const;
  std::string where(const toml::node& node) const { return where(node.source()); }
  /// The sub-table `key` of this layer's table, null if absent; throws ConfigError if `key`
  /// is there but not a table.
  const toml::table* subtable(std::string_view key, std::string_view context) const;
  /// `path` as the file it names: relative to path_base unless absolute.
  std::string resolve_path(const std::string& path) const;
};

}  // namespace vsclab::loader
