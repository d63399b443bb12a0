#include "vsclab/core/registry.h"

#include <fmt/format.h>

namespace vsclab {

void throw_unknown_component(std::string_view kind, std::string_view name,
                             const std::vector<std::string>& known) {
  std::string list;
  for (std::size_t i = 0; i < known.size(); ++i) list += (i ? ", " : "") + known[i];
  const std::string near = nearest_name(name, known);
  throw ConfigError(fmt::format("unknown {} \"{}\"{}; known {}: {}",
                                kind.substr(0, kind.size() - 1), name,
                                near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near),
                                kind, list.empty() ? "(none)" : list));
}

void throw_duplicate_component(std::string_view kind, std::string_view name,
                               std::string_view existing_origin, std::string_view new_origin) {
  throw ConfigError(fmt::format("{}: the name \"{}\" from {} is already registered (from {})", kind,
                                name, new_origin, existing_origin));
}

void check_component_name(std::string_view kind, std::string_view name, std::string_view reported,
                          std::string_view schema_name) {
  if (reported == name && schema_name == name) return;
  throw ConfigError(fmt::format(
      "{}: \"{}\" cannot be registered: the class reports the name \"{}\" (the type name given to "
      "its "
      "base class) and its parameter schema the name \"{}\"; a component's name is written once, "
      "as its kName, and used for the schema, the base class and the registration",
      kind, name, reported, schema_name));
}

}  // namespace vsclab
