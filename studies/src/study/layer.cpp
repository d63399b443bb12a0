#include "study/layer.h"

#include <fmt/format.h>

#include <filesystem>

#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {

std::string Layer::where(const toml::source_region& source) const {
  if (from_file && source.begin.line > 0)
    return fmt::format("{}:{}:{}", origin, source.begin.line, source.begin.column);
  return origin;
}

const toml::table* Layer::subtable(std::string_view key, std::string_view context) const {
  const toml::node* n = table->get(key);
  if (!n) return nullptr;
  if (!n->is_table())
    throw ConfigError(fmt::format("{}: {}: {} = {} must be a table, {{ key = value, ... }}",
                                  where(*n), context, key, node_text(*n)));
  return n->as_table();
}

std::string Layer::resolve_path(const std::string& path) const {
  const std::filesystem::path p(path);
  if (p.is_absolute() || path_base.empty()) return path;
  return (std::filesystem::path(path_base) / p).lexically_normal().generic_string();
}

}  // namespace vsclab::loader
