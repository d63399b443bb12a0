#include "study/dotted_key.h"

#include <algorithm>

namespace vsclab::loader {

std::vector<std::string> dotted_key_parts(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(key.find('.', begin), key.size());
    const std::string_view part = key.substr(begin, end - begin);
    const std::size_t first = part.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    parts.emplace_back(part.substr(first, part.find_last_not_of(" \t") - first + 1));
    if (end == key.size()) return parts;
    begin = end + 1;
  }
}

bool insert_at(toml::table& t, const std::vector<std::string>& parts, const toml::node& value) {
  if (parts.empty()) return false;
  toml::table* at = &t;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* n = at->get(parts[i]);
    if (!n) n = &at->insert(parts[i], toml::table{}).first->second;
    if (!n->is_table()) return false;
    at = n->as_table();
  }
  return at->insert(parts.back(), value).second;
}

}  // namespace vsclab::loader
