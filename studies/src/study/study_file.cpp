#include "study/study_file.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "study/dotted_key.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

/// The study file's text: `text` if given, else the file's bytes.
std::string read_text(const std::string& source, const std::string* text) {
  if (text) return *text;
  if (!std::filesystem::exists(source))
    throw ConfigError(fmt::format("{}: cannot open the study file (no such file)", source));
  std::ifstream in(source, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("{}: cannot read the study file", source));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

toml::table parse_document(const std::string& source, const std::string& text) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw ConfigError(
        fmt::format("{}:{}:{}: malformed TOML: {}", source, b.line, b.column, e.description()));
  }
}

/// The table `{ KEY = VALUE }` of `--set <head>.KEY=VALUE`. VALUE is read as a TOML value;
/// anything that is not one (a bare word) is the string itself.
toml::table override_table(const std::vector<std::string>& key, const std::string& value) {
  toml::table out;
  try {
    // toml++ parses documents, not lone values: VALUE is read as the value of a one-key document.
    const toml::table doc = toml::parse("value = " + value);
    if (const toml::node* v = doc.get("value"); v && doc.size() == 1) {
      insert_at(out, key, *v);
      return out;
    }
  } catch (const toml::parse_error&) {
  }
  insert_at(out, key, toml::value<std::string>(value));
  return out;
}

}  // namespace

StudyFile::StudyFile(const std::string& source, const std::string* text,
                     const std::vector<std::string>& overrides)
    : source_(source),
      text_(read_text(source, text)),
      doc_(parse_document(source, text_)),
      folder_(std::filesystem::path(source).parent_path().generic_string()),
      root_{&doc_, source_, true, folder_} {
  for (const auto& o : overrides) add_override(o);
}

void StudyFile::add_override(const std::string& text) {
  const auto eq = text.find('=');
  const std::string origin = "--set " + text;
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(fmt::format(
        "{}: expected KEY=VALUE (KEY: defaults.<key>, all.<key> or <run>.<key>)", origin));
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  const auto dot = key.find('.');
  if (dot == std::string::npos)
    throw ConfigError(fmt::format(
        "{}: KEY must start with defaults., all. or a run name, e.g. test1.controller.V", origin));
  const std::vector<std::string> parts = dotted_key_parts(key.substr(dot + 1));
  if (parts.empty())
    throw ConfigError(
        fmt::format("{}: \"{}\" is not a dotted key (names joined by '.', e.g. controller.V)",
                    origin, key.substr(dot + 1)));
  for (const char* fixed : {"name", "extends", "paper", "description"})
    if (parts.front() == fixed)
      throw ConfigError(
          fmt::format("{}: \"{}\" cannot be overridden from the command line", origin, fixed));
  auto table = std::make_unique<toml::table>(override_table(parts, value));
  Layer layer{table.get(), origin, false, ""};  // a path given on the command line: from the cwd
  overrides_.push_back({key.substr(0, dot), std::move(table), std::move(layer)});
}

void StudyFile::check_top_level() const {
  check_keys(root_, doc_, "study file",
             {"study", "defaults", "run", "sweep", "figure", "report", "tune", "analysis",
              "specification", "falsify"});
}

void StudyFile::read_study_table(Study& st) const {
  const toml::table* s = root_.subtable("study", "study file");
  if (!s)
    throw ConfigError(
        fmt::format("{}: missing the [study] table (with at least name = \"...\")", source_));
  check_keys(root_, *s, "[study]", {"name", "description", "plugins", "seed"});
  if (const toml::node* sd = s->get("seed")) {
    if (!sd->as_integer() || sd->as_integer()->get() < 0)
      throw ConfigError(fmt::format(
          "{}: [study]: seed = {} must be an integer >= 0 (the root of the sweeps' random "
          "draws){}",
          root_.where(*sd), node_text(*sd), integer_note(*sd)));
    st.seed = static_cast<std::uint64_t>(sd->as_integer()->get());
  }
  if (const toml::node* pl = s->get("plugins")) {
    bool ok = pl->is_array();
    if (ok)
      for (const auto& e : *pl->as_array()) ok = ok && e.is_string();
    if (!ok)
      throw ConfigError(fmt::format(
          "{}: [study]: plugins must be a list of plug-in file paths (relative to the study file)",
          root_.where(*pl)));
  }
  const TableReader get(root_, *s, "[study]");
  st.name = get.str("name", true);
  if (st.name.empty() || st.name.find_first_of("/\\ \t") != std::string::npos || st.name == "." ||
      st.name == "..")
    throw ConfigError(fmt::format(
        "{}: [study]: name = \"{}\" must be a plain folder name (no '/', '\\' or spaces): "
        "it names the default output folder results/<name>",
        root_.where(*s->get("name")), st.name));
  st.description = get.str("description", false);
}

void StudyFile::index_runs() {
  const toml::node* runs = doc_.get("run");
  if (runs && !runs->is_array_of_tables())  // [run], or run = ...: at its place in the file
    throw ConfigError(fmt::format("{}: run must be an array of tables ([[run]], one per run)",
                                  root_.where(*runs)));
  if (!runs || runs->as_array()->empty())
    throw ConfigError(fmt::format("{}: a study needs at least one [[run]] table", source_));
  for (const auto& n : *runs->as_array()) {
    const toml::table& t = *n.as_table();
    const std::string name =
        TableReader(root_, t, "[[run]]").file_name("name", "it names the run's files");
    if (run_tables_.count(name))
      throw ConfigError(
          fmt::format("{}: a run named \"{}\" is already defined", root_.where(t), name));
    run_tables_[name] = &t;
    run_order_.push_back(name);
  }
}

bool StudyFile::has_run(const std::string& name) const {
  return run_tables_.count(name) > 0 || generated_.count(name) > 0;
}

void StudyFile::add_generated(GeneratedRun run) {
  auto table = std::make_unique<toml::table>(std::move(run.table));
  auto resolved = std::make_unique<toml::table>(std::move(run.resolved));
  Layer layer{table.get(), run.origin, false, folder_};  // its values are the file's
  Layer resolved_layer{resolved.get(), std::move(run.origin), false, ""};
  generated_order_.push_back(run.name);
  generated_[run.name] = {std::move(run.base), std::move(run.sweep), std::move(table),
                          std::move(resolved), std::move(layer),     std::move(resolved_layer)};
}

void StudyFile::check_override_targets() const {
  for (const auto& o : overrides_)
    if (o.head != "defaults" && o.head != "all" && !has_run(o.head))
      throw ConfigError(
          fmt::format("--set: \"{}\" is neither \"defaults\", \"all\" nor a run of {} (runs: {})",
                      o.head, source_, join(run_order_)));
}

std::string StudyFile::run_location(const std::string& name) const {
  if (auto g = generated_.find(name); g != generated_.end()) return g->second.layer.origin;
  return fmt::format("{}:{}", source_, run_tables_.at(name)->source().begin.line);
}

RunSource StudyFile::run_source(const std::string& name, const Layer* design) const {
  RunSource out{name, "", run_location(name), {}};
  if (auto g = generated_.find(name); g != generated_.end()) {
    // The base run as it is run (its file layers and --set <base>.*), the case's values, then
    // --set all.* and --set <case>.*.
    out.sweep = g->second.sweep;
    out.layers = file_layers(g->second.base);
    for (const auto& o : overrides_)
      if (o.head == g->second.base) out.layers.push_back(o.layer);
    if (!g->second.resolved->empty()) out.layers.push_back(g->second.resolved_layer);
    out.layers.push_back(g->second.layer);
  } else {
    out.layers = file_layers(name);
  }
  if (design) out.layers.push_back(*design);
  append_overrides(out.layers, "all");
  append_overrides(out.layers, name);
  return out;
}

void StudyFile::append_overrides(std::vector<Layer>& out, const std::string& head) const {
  for (const auto& o : overrides_)
    if (o.head == head) out.push_back(o.layer);
}

std::vector<Layer> StudyFile::file_layers(const std::string& name) const {
  std::vector<Layer> out;
  if (const toml::table* d = root_.subtable("defaults", "study file")) {
    for (auto&& [k, v] : *d)
      if (k.str() == "name" || k.str() == "extends")
        throw ConfigError(fmt::format("{}: [defaults]: \"{}\" belongs in a [[run]]",
                                      root_.where(k.source()), k.str()));
    out.push_back({d, source_, true, folder_});
  }
  append_overrides(out, "defaults");
  // The extends chain, from the run to its oldest ancestor.
  std::vector<const toml::table*> chain;
  std::set<std::string> seen;
  for (std::string cur = name;;) {
    if (!seen.insert(cur).second)
      throw ConfigError(
          fmt::format("{}: run \"{}\": extends forms a cycle", run_location(name), name));
    const toml::table* t = run_tables_.at(cur);
    chain.push_back(t);
    const toml::node* e = t->get("extends");
    if (!e) break;
    if (!e->is_string())
      throw ConfigError(fmt::format("{}: run \"{}\": extends = {} must be the name of another run",
                                    root_.where(*e), cur, node_text(*e)));
    const std::string parent = e->as_string()->get();
    if (!run_tables_.count(parent))
      throw ConfigError(fmt::format(
          "{}: run \"{}\": extends = \"{}\" is not a run of this study{}; "
          "runs: {}",
          root_.where(*e), cur, parent, did_you_mean(parent, run_order_), join(run_order_)));
    cur = parent;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    out.push_back({*it, source_, true, folder_});
  return out;
}

}  // namespace vsclab::loader
