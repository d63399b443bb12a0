#include "study/key_location.h"

#include <fmt/format.h>

namespace vsclab::loader {
namespace {

bool key_char(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
         ch == '_';
}

}  // namespace

std::string key_location(const ComponentConfig& c, std::string_view key) {
  if (auto it = c.locations.find(std::string(key)); it != c.locations.end()) return it->second;
  for (std::size_t i = 0; i < key.size();) {
    if (!key_char(key[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < key.size() && key_char(key[end])) ++end;
    if (auto it = c.locations.find(std::string(key.substr(i, end - i))); it != c.locations.end())
      return it->second;
    i = end;
  }
  return c.table_location;
}

void throw_at_key(const ParamError& e, const ComponentConfig& c, const std::string& context) {
  throw ConfigError(fmt::format("{}: {}: {} = {} {}", key_location(c, e.key()), context, e.key(),
                                e.value(), e.rule()));
}

}  // namespace vsclab::loader
