#pragma once
/// \file toml_text_edit.h
/// Edits of a TOML file's text at the places its parsed nodes came from (private to
/// vsclab_studies): a value is replaced where it is written, or added to the table that holds
/// its path, and everything else of the text (comments, layout, the other values as the user
/// wrote them) is kept byte for byte. `vsclab tune` writes tuned.toml this way.
///
/// toml++ records where each node was parsed (line and column, counted in code points, of its
/// first and one past its last character; a table's is its header, or its first dotted key);
/// the edits are collected against the original text and applied together.

#include <toml++/toml.h>

#include <cstddef>
#include <string>
#include <vector>

namespace vsclab::loader {

/// A TOML value as it is written: a float in the shortest form that reads back as the same
/// double ("0.1", "714.9742304833808", "1000.0"), strings as toml++ quotes them, arrays and
/// tables inline (`[ 1.0, 2.0 ]`, `{ type = "integrator" }`).
std::string toml_text(const toml::node& value);

class TomlTextEdit {
 public:
  /// `text` is the text the document whose tables are passed to set() was parsed from.
  explicit TomlTextEdit(std::string text);

  /// Sets the key `path` (its parts) of `table`, a standard table of that document (e.g. a
  /// [[run]]), to `value`: replaces the value where the file writes it; else adds `k = v` to the
  /// inline table that holds the path's first missing part (`{ type = "vsc2", V = 2.5 }`), or a
  /// line `a.b = v` below the header of the standard table that does. An array of tables with
  /// headers ([[run.filters]]) set to an array of as many tables is set element by element.
  /// A path that ends in an array and a number from 1 ("V", "values", "2") sets that entry.
  void set(const toml::table& table, const std::vector<std::string>& path, const toml::node& value);

  /// The text with every edit.
  std::string apply() const;

 private:
  struct Edit {
    std::size_t begin, end;  ///< the bytes replaced (begin == end: an insertion)
    std::string text;
  };
  std::size_t offset(const toml::source_position& p) const;
  void insert_into(const toml::table& holder, const toml::table& section,
                   const std::vector<std::string>& section_path,
                   const std::vector<std::string>& rest, const toml::node& value);

  std::string text_;
  std::vector<std::size_t> line_starts_;
  std::vector<Edit> edits_;
};

}  // namespace vsclab::loader
