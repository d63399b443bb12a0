#include "study/toml_text_edit.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace vsclab::loader {
namespace {

/// A key as TOML writes it: bare when it can be, else quoted.
std::string key_text(const std::string& k) {
  const bool bare = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  if (bare) return k;
  std::ostringstream os;
  os << toml::value<std::string>(k);
  return os.str();
}

std::string dotted_text(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out.append(out.empty() ? "" : ".").append(key_text(p));
  return out;
}

/// A UTF-8 continuation byte (10xxxxxx): not the start of a code point.
bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

std::string toml_text(const toml::node& value) {
  if (const auto* d = value.as_floating_point()) {
    std::string s = fmt::format("{}", d->get());  // the shortest form that reads back the same
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
    return s;
  }
  if (const auto* i = value.as_integer()) return fmt::format("{}", i->get());
  if (const auto* b = value.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = value.as_array()) {
    if (a->empty()) return "[]";
    std::string out = "[ ";
    for (std::size_t k = 0; k < a->size(); ++k) out += (k ? ", " : "") + toml_text(*a->get(k));
    return out + " ]";
  }
  if (const auto* t = value.as_table()) {
    if (t->empty()) return "{}";
    std::string out = "{ ";
    bool first = true;
    for (auto&& [k, v] : *t) {
      out +=
          fmt::format("{}{} = {}", first ? "" : ", ", key_text(std::string(k.str())), toml_text(v));
      first = false;
    }
    return out + " }";
  }
  std::ostringstream os;  // strings, dates and times as toml++ writes them
  value.visit([&](auto&& v) {
    if constexpr (toml::is_value<decltype(v)>) os << v;
  });
  return os.str();
}

TomlTextEdit::TomlTextEdit(std::string text) : text_(std::move(text)) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

std::size_t TomlTextEdit::offset(const toml::source_position& p) const {
  std::size_t i = line_starts_.at(p.line - 1);
  for (std::size_t cp = 1; cp < p.column && i < text_.size(); ++cp) {
    ++i;
    while (i < text_.size() && continuation(text_[i])) ++i;
  }
  return i;
}

namespace {

/// Whether `t` is a standard table written with a header ([a.b] or [[a]]), not an inline table
/// or a table made by dotted keys.
bool has_header(const toml::table& t, const std::string& text, std::size_t begin) {
  return !t.is_inline() && begin < text.size() && text[begin] == '[';
}

/// An array of tables written with [[...]] headers.
bool array_of_header_tables(const toml::array& a) {
  return !a.empty() && std::all_of(a.begin(), a.end(), [](const toml::node& n) {
    return n.is_table() && !n.as_table()->is_inline();
  });
}

}  // namespace

void TomlTextEdit::set(const toml::table& table, const std::vector<std::string>& path,
                       const toml::node& value) {
  if (path.empty()) throw std::invalid_argument("TomlTextEdit::set: empty path");
  const toml::table* section = &table;  // the nearest table with a header
  std::vector<std::string> from_section;
  const toml::table* cur = &table;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const toml::node* child = cur->get(path[i]);
    if (!child) {
      insert_into(*cur, *section, from_section, {path.begin() + static_cast<long>(i), path.end()},
                  value);
      return;
    }
    const toml::table* sub = child->as_table();
    const toml::array* arr = child->as_array();
    const bool last = i + 1 == path.size();
    if (last && arr && value.is_array() && array_of_header_tables(*arr) &&
        value.as_array()->size() == arr->size()) {
      // [[run.filters]] sections: each element's keys where they are.
      for (std::size_t k = 0; k < arr->size(); ++k) {
        const toml::table* want = value.as_array()->get(k)->as_table();
        if (!want) throw std::invalid_argument("TomlTextEdit::set: a table per element expected");
        for (auto&& [key, v] : *want) set(*arr->get(k)->as_table(), {std::string(key.str())}, v);
      }
      return;
    }
    if (last && sub && !sub->is_inline() && value.is_table()) {
      // A table written with a header or dotted keys: its keys one by one.
      for (auto&& [key, v] : *value.as_table()) {
        std::vector<std::string> p = path;
        p.push_back(std::string(key.str()));
        set(table, p, v);
      }
      return;
    }
    if (last) {
      if (toml_text(*child) == toml_text(value)) return;  // the same value: the text as written
      edits_.push_back(
          {offset(child->source().begin), offset(child->source().end), toml_text(value)});
      return;
    }
    if (arr && i + 2 == path.size() && !path[i + 1].empty() &&
        path[i + 1].find_first_not_of("0123456789") == std::string::npos) {
      // An entry of an array by number from 1 (a schedule's value, "V.values.2").
      const std::size_t n = std::stoul(path[i + 1]);
      if (n < 1 || n > arr->size())
        throw std::invalid_argument(
            fmt::format("TomlTextEdit::set: \"{}\" has no entry {}", path[i], path[i + 1]));
      const toml::node& entry = *arr->get(n - 1);
      if (toml_text(entry) != toml_text(value))
        edits_.push_back(
            {offset(entry.source().begin), offset(entry.source().end), toml_text(value)});
      return;
    }
    if (!sub)
      throw std::invalid_argument(fmt::format("TomlTextEdit::set: \"{}\" is not a table", path[i]));
    from_section.push_back(path[i]);
    if (has_header(*sub, text_, offset(sub->source().begin))) {
      section = sub;
      from_section.clear();
    }
    cur = sub;
  }
}

void TomlTextEdit::insert_into(const toml::table& holder, const toml::table& section,
                               const std::vector<std::string>& section_path,
                               const std::vector<std::string>& rest, const toml::node& value) {
  if (holder.is_inline()) {
    // Before the closing brace, after the last key's value: `{ a = 1, k = v }`.
    const std::size_t brace = offset(holder.source().end) - 1;
    std::size_t at = brace;
    while (at > 0 && (text_[at - 1] == ' ' || text_[at - 1] == '\t')) --at;
    const bool empty = text_[at - 1] == '{';
    const std::string kv = dotted_text(rest) + " = " + toml_text(value);
    edits_.push_back({at, at, empty ? " " + kv + (at == brace ? " " : "") : ", " + kv});
    return;
  }
  // A line of its own just below the header of the section that holds it.
  const std::size_t begin = offset(section.source().begin);
  if (!has_header(section, text_, begin))
    throw std::invalid_argument("TomlTextEdit::set: the table has no header to add a key below");
  std::size_t eol = text_.find('\n', begin);
  if (eol == std::string::npos) eol = text_.size();
  std::vector<std::string> key = section_path;
  key.insert(key.end(), rest.begin(), rest.end());
  std::string line = "\n";
  line.append(dotted_text(key)).append(" = ").append(toml_text(value));
  edits_.push_back({eol, eol, std::move(line)});
}

std::string TomlTextEdit::apply() const {
  // Back to front, so that each edit's offsets still hold; at one place the last edit first,
  // so that insertions there read in the order they were made.
  std::vector<std::size_t> order(edits_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return edits_[a].begin != edits_[b].begin ? edits_[a].begin > edits_[b].begin : a > b;
  });
  std::string out = text_;
  for (const std::size_t i : order)
    out.replace(edits_[i].begin, edits_[i].end - edits_[i].begin, edits_[i].text);
  return out;
}

}  // namespace vsclab::loader
