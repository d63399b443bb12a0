#include "vsclab/studies/study.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <toml++/toml.h>

#include "vsclab/core/error.h"
#include "vsclab/studies/sweep_random.h"

namespace vsclab {
namespace {

/// One source of keys for a run: a table of the study file or of a --set override.
struct Layer {
  const toml::table* table;
  std::string origin;  ///< file path, or "--set KEY=VALUE"
  bool from_file;
};

std::string where(const Layer& l, const toml::source_region& src) {
  if (l.from_file && src.begin.line > 0) return fmt::format("{}:{}:{}", l.origin, src.begin.line, src.begin.column);
  return l.origin;
}

std::string join(const std::vector<std::string>& xs) {
  std::string out;
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + xs[i];
  return out;
}

[[noreturn]] void unknown_key(const std::string& loc, const std::string& context, const std::string& key,
                              const std::vector<std::string>& known) {
  const std::string near = nearest_name(key, known);
  throw ConfigError(fmt::format("{}: {}: unknown key \"{}\"{}; allowed keys: {}", loc, context, key,
                                near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), join(known)));
}

/// A TOML value as a parameter value, or an error naming where it is.
ParamValue to_param(const toml::node& n, const std::string& loc, const std::string& context, const std::string& key) {
  if (auto v = n.as_integer()) return static_cast<std::int64_t>(v->get());
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_boolean()) return v->get();
  if (auto v = n.as_string()) return v->get();
  if (auto a = n.as_array()) {
    std::vector<double> xs;
    for (const auto& e : *a) {
      if (auto i = e.as_integer()) xs.push_back(static_cast<double>(i->get()));
      else if (auto d = e.as_floating_point()) xs.push_back(d->get());
      else throw ConfigError(fmt::format("{}: {}: {} must be a list of numbers", loc, context, key));
    }
    return xs;
  }
  throw ConfigError(fmt::format("{}: {}: {} has a value type that is not supported here (a table or a date)", loc,
                                context, key));
}

std::string node_text(const toml::node& n) {
  if (const auto* s = n.as_string()) return to_string(ParamValue(s->get()));
  if (const auto* b = n.as_boolean()) return to_string(ParamValue(b->get()));
  if (n.is_number()) return to_string(n.is_integer() ? ParamValue(static_cast<std::int64_t>(n.as_integer()->get()))
                                                     : ParamValue(n.as_floating_point()->get()));
  std::ostringstream os;
  n.visit([&](auto&& v) {
    if constexpr (toml::is_table<decltype(v)>) os << "{...}";
    else os << v;
  });
  return os.str();
}

const toml::table* subtable(const Layer& l, const std::string& key, const std::string& context) {
  const toml::node* n = l.table->get(key);
  if (!n) return nullptr;
  if (!n->is_table())
    throw ConfigError(fmt::format("{}: {}: \"{}\" must be a table", where(l, n->source()), context, key));
  return n->as_table();
}

void collect_into(ComponentConfig& out, const Layer& l, const toml::table& t, const std::vector<ParamSpec>& specs,
                  const std::string& context, const std::string& component, const std::set<std::string>& skip) {
  std::vector<std::string> known(skip.begin(), skip.end());
  for (const auto& s : specs) known.push_back(s.name);
  if (out.table_location.empty() || l.from_file) out.table_location = where(l, t.source());
  for (auto&& [k, node] : t) {
    const std::string key(k.str());
    if (skip.count(key)) continue;
    const std::string loc = where(l, k.source());
    auto it = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (it == specs.end()) unknown_key(loc, context, key, known);
    const ParamValue raw = to_param(node, loc, context, key);
    try {
      out.params[key] = it->coerce(raw, component);
    } catch (const ParamError& e) {
      throw ConfigError(fmt::format("{}: {}: {} = {} {}", loc, context, key, node_text(node), e.rule()));
    }
    out.locations[key] = loc;
  }
}

/// Rethrows a component's own check (a ParamError from its constructor) at the key's location.
[[noreturn]] void relocate(const ParamError& e, const ComponentConfig& c, const std::string& context) {
  auto it = c.locations.find(e.key());
  if (it == c.locations.end() && e.key().find('.') != std::string::npos) it = c.locations.find(e.key().substr(e.key().find('.') + 1));
  const std::string loc = it != c.locations.end() ? it->second : c.table_location;
  throw ConfigError(fmt::format("{}: {}: {} = {} {}", loc, context, e.key(), e.value(), e.rule()));
}

ParamMap effective_params(const std::vector<ParamSpec>& specs, const ParamMap& given) {
  ParamMap out;
  for (const auto& s : specs) {
    auto it = given.find(s.name);
    out.emplace(s.name, it != given.end() ? it->second : s.default_value);
  }
  return out;
}

struct Getter {
  const Layer& l;
  const toml::table& t;
  std::string context;

  const toml::node* node(const char* key) const { return t.get(key); }
  std::string loc(const toml::node* n) const { return where(l, n ? n->source() : t.source()); }
  std::string str(const char* key, bool required, std::string def = {}) const {
    const toml::node* n = node(key);
    if (!n) {
      if (required) throw ConfigError(fmt::format("{}: {}: missing required key \"{}\"", loc(nullptr), context, key));
      return def;
    }
    if (!n->is_string()) throw ConfigError(fmt::format("{}: {}: {} = {} must be a string", loc(n), context, key, node_text(*n)));
    return n->as_string()->get();
  }
  std::vector<std::string> strs(const char* key, bool required) const {
    const toml::node* n = node(key);
    if (!n) {
      if (required) throw ConfigError(fmt::format("{}: {}: missing required key \"{}\"", loc(nullptr), context, key));
      return {};
    }
    std::vector<std::string> out;
    if (n->is_array())
      for (const auto& e : *n->as_array()) {
        if (!e.is_string()) throw ConfigError(fmt::format("{}: {}: {} must be a list of strings", loc(n), context, key));
        out.push_back(e.as_string()->get());
      }
    else
      throw ConfigError(fmt::format("{}: {}: {} must be a list of strings", loc(n), context, key));
    return out;
  }
  double num(const char* key, double def, Range r) const {
    const toml::node* n = node(key);
    if (!n) return def;
    double v;
    if (auto d = n->as_floating_point()) v = d->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    else throw ConfigError(fmt::format("{}: {}: {} = {} must be a number", loc(n), context, key, node_text(*n)));
    if (!r.contains(v)) throw ConfigError(fmt::format("{}: {}: {} = {} must be {}", loc(n), context, key, node_text(*n), r.describe()));
    return v;
  }
  std::vector<double> pair(const char* key) const {
    const toml::node* n = node(key);
    if (!n) return {};
    std::vector<double> out;
    if (n->is_array())
      for (const auto& e : *n->as_array()) {
        if (auto d = e.as_floating_point()) out.push_back(d->get());
        else if (auto i = e.as_integer()) out.push_back(static_cast<double>(i->get()));
      }
    if (out.size() != 2 || !(out[0] < out[1]) || !std::isfinite(out[0]) || !std::isfinite(out[1]))
      throw ConfigError(fmt::format("{}: {}: {} = {} must be [min, max] with min < max", loc(n), context, key, node_text(*n)));
    return out;
  }
};

/// Throws unless `m` names a metric: "<loc>: <context>: <key> = "m" is not a metric (did you mean ...?)".
void require_metric(const std::string& m, const std::string& loc, const std::string& context, const std::string& key) {
  if (find_metric(m)) return;
  const std::string near = nearest_name(m, metric_names());
  throw ConfigError(fmt::format("{}: {}: {} = \"{}\" is not a metric{}", loc, context, key, m,
                                near.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", near)));
}

const std::vector<std::string> kRunSpecialKeys = {"name", "description", "paper", "extends", "plant", "actuator",
                                                  "controller", "filters", "saturation", "sensor"};

/// The study file and the overrides, resolved into runs.
class Loader {
 public:
  /// `text` null: read the file; otherwise parse `text`, naming it `file` in messages.
  Loader(const std::filesystem::path& file, const Catalog& catalog, const std::vector<std::string>& overrides,
         const std::string* text = nullptr)
      : file_(file.string()), catalog_(catalog) {
    try {
      doc_ = text ? toml::parse(*text, file_) : toml::parse_file(file_);
    } catch (const toml::parse_error& e) {
      const auto& b = e.source().begin;
      if (!text && !std::filesystem::exists(file))
        throw ConfigError(fmt::format("{}: cannot open the study file (no such file)", file_));
      throw ConfigError(fmt::format("{}:{}:{}: malformed TOML: {}", file_, b.line, b.column, e.description()));
    }
    for (const auto& o : overrides) parse_override(o);
  }

  PreparedStudy load() {
    PreparedStudy ps;
    prepared_ = &ps;
    Study& st = ps.study;
    st.source = file_;
    check_top_level();
    const Layer root{&doc_, file_, true};
    if (const toml::table* s = subtable(root, "study", "study file")) {
      check_keys(root, *s, "[study]", {"name", "description", "plugins", "seed"});
      if (const toml::node* sd = s->get("seed")) {
        if (!sd->as_integer() || sd->as_integer()->get() < 0)
          throw ConfigError(fmt::format("{}: [study]: seed = {} must be an integer >= 0 (the root of the sweeps' random draws)",
                                        where(root, sd->source()), node_text(*sd)));
        st.seed = static_cast<std::uint64_t>(sd->as_integer()->get());
      }
      if (const toml::node* pl = s->get("plugins")) {
        bool ok = pl->is_array();
        if (ok)
          for (const auto& e : *pl->as_array()) ok = ok && e.is_string();
        if (!ok)
          throw ConfigError(fmt::format("{}: [study]: plugins must be a list of plug-in file paths (relative to the study file)",
                                        where(root, pl->source())));
      }
      st.name = get_string(root, *s, "name", "[study]", true);
      if (st.name.empty() || st.name.find_first_of("/\\ \t") != std::string::npos || st.name == "." || st.name == "..")
        throw ConfigError(fmt::format("{}: [study]: name = \"{}\" must be a plain folder name (no '/', '\\' or spaces): "
                                      "it names the default output folder results/<name>", where(root, s->get("name")->source()), st.name));
      st.description = get_string(root, *s, "description", "[study]", false);
    } else {
      throw ConfigError(fmt::format("{}: missing the [study] table (with at least name = \"...\")", file_));
    }
    const toml::node* runs = doc_.get("run");
    if (!runs || !runs->is_array_of_tables() || runs->as_array()->empty())
      throw ConfigError(fmt::format("{}: a study needs at least one [[run]] table", file_));
    // Index runs by name.
    for (const auto& n : *runs->as_array()) {
      const toml::table& t = *n.as_table();
      const Layer l{&t, file_, true};
      const std::string name = get_string(l, t, "name", "[[run]]", true);
      if (name.empty() || name.find_first_of("/\\. \t") != std::string::npos)
        throw ConfigError(fmt::format("{}: [[run]] name = \"{}\" must be non-empty without '/', '\\', '.' or spaces",
                                      where(l, t.source()), name));
      if (run_tables_.count(name))
        throw ConfigError(fmt::format("{}: a run named \"{}\" is already defined", where(l, t.source()), name));
      run_tables_[name] = &t;
      run_order_.push_back(name);
    }
    read_sweeps(st);
    for (const auto& [name, _] : overrides_)
      if (name != "defaults" && name != "all" && !run_tables_.count(name) && !generated_.count(name))
        throw ConfigError(fmt::format("--set: \"{}\" is neither \"defaults\", \"all\" nor a run of {} (runs: {})", name,
                                      file_, join(run_order_)));
    std::vector<std::string> all_runs = run_order_;
    all_runs.insert(all_runs.end(), sweep_case_names_.begin(), sweep_case_names_.end());
    for (const auto& name : all_runs) {
      st.runs.push_back(resolve_run(name));
      RunConfig& rc = st.runs.back();
      for (const auto& sc : st.sweeps)
        if (sc.name == rc.sweep) rc.write_signals = sc.signals;
      try {
        ps.simulators.emplace_back(build_loop(rc, catalog_), rc.settings);
      } catch (const ParamError& e) {
        // A component's own cross-field check: report it where the key was set.
        std::vector<std::pair<const ComponentConfig*, std::string>> parts = {
            {&rc.settings_config, "run settings"}, {&rc.plant, "plant"}, {&rc.actuator, "actuator"},
            {&rc.controller, "controller"}, {&rc.sensor_config, "sensor"}, {&rc.saturation_config, "saturation"}};
        for (std::size_t i = 0; i < rc.filters.size(); ++i) parts.emplace_back(&rc.filters[i], fmt::format("filters[{}]", i + 1));
        for (const auto& [cfg, label] : parts)
          if (cfg->type == e.component() || (e.component() == "run" && cfg == &rc.settings_config)) {
            std::string key = e.key();
            if ((key.rfind("controller.", 0) == 0 || key.rfind("sensor.", 0) == 0) && cfg == &rc.settings_config) continue;
            relocate(e, *cfg, fmt::format("run \"{}\", {} ({})", name, label, cfg->type));
          }
        if (e.key().rfind("controller.", 0) == 0) relocate(e, rc.controller, fmt::format("run \"{}\", controller", name));
        if (e.key().rfind("sensor.", 0) == 0) relocate(e, rc.sensor_config, fmt::format("run \"{}\", sensor", name));
        throw ConfigError(fmt::format("{}: run \"{}\": {}", run_location(name), name, e.what()));
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("{}: run \"{}\": {}", run_location(name), name, e.what()));
      }
    }
    std::map<std::string, std::size_t> index_of;
    for (std::size_t i = 0; i < st.runs.size(); ++i) index_of[st.runs[i].name] = i;
    for (auto& sc : st.sweeps)
      for (std::size_t c = 0; c < sc.values.size(); ++c) sc.runs.push_back(index_of.at(fmt::format("{}_{:03}", sc.name, c)));
    read_figures(st);
    read_report(st);
    return ps;
  }

 private:
  void parse_override(const std::string& text) {
    const auto eq = text.find('=');
    const std::string origin = "--set " + text;
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(fmt::format("{}: expected KEY=VALUE (KEY: defaults.<key>, all.<key> or <run>.<key>)", origin));
    const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
    const auto dot = key.find('.');
    if (dot == std::string::npos)
      throw ConfigError(fmt::format("{}: KEY must start with defaults., all. or a run name, e.g. test1.controller.V", origin));
    const std::string head = key.substr(0, dot), rest = key.substr(dot + 1);
    toml::table t;
    try {
      t = toml::parse(rest + " = " + value);
    } catch (const toml::parse_error&) {
      try {  // a bare word is taken as a string
        t = toml::parse(rest + " = \"" + value + "\"");
      } catch (const toml::parse_error& e) {
        throw ConfigError(fmt::format("{}: cannot read the value: {}", origin, e.description()));
      }
    }
    for (const char* fixed : {"name", "extends", "paper", "description"})
      if (t.contains(fixed))
        throw ConfigError(fmt::format("{}: \"{}\" cannot be overridden from the command line", origin, fixed));
    override_tables_.push_back(std::make_unique<toml::table>(std::move(t)));
    overrides_.emplace_back(head, Layer{override_tables_.back().get(), origin, false});
  }

  void check_top_level() {
    const Layer root{&doc_, file_, true};
    check_keys(root, doc_, "study file", {"study", "defaults", "run", "sweep", "figure", "report"});
  }

  void check_keys(const Layer& l, const toml::table& t, const std::string& context, const std::vector<std::string>& allowed) {
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) unknown_key(where(l, k.source()), context, key, allowed);
    }
  }

  std::string get_string(const Layer& l, const toml::table& t, const std::string& key, const std::string& context,
                         bool required) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) throw ConfigError(fmt::format("{}: {}: missing required key \"{}\"", where(l, t.source()), context, key));
      return {};
    }
    if (!n->is_string())
      throw ConfigError(fmt::format("{}: {}: {} = {} must be a string", where(l, n->source()), context, key, node_text(*n)));
    return n->as_string()->get();
  }

  std::string run_location(const std::string& name) const {
    if (auto g = generated_.find(name); g != generated_.end()) return g->second.layer.origin;
    return fmt::format("{}:{}", file_, run_tables_.at(name)->source().begin.line);
  }

  /// Layers of a run, lowest priority first.
  std::vector<Layer> layers_of(const std::string& name) {
    std::vector<Layer> out;
    if (auto g = generated_.find(name); g != generated_.end()) {
      // The base run as it is run (its file layers and --set <base>.*), the case's values, then
      // --set all.* and --set <case>.*.
      out = layers_of(g->second.base, false);
      for (const auto& [head, l] : overrides_)
        if (head == g->second.base) out.push_back(l);
      out.push_back(g->second.layer);
      append_overrides(out, name);
      return out;
    }
    out = layers_of(name, false);
    append_overrides(out, name);
    return out;
  }

  void append_overrides(std::vector<Layer>& out, const std::string& name) const {
    for (const auto& [head, l] : overrides_)
      if (head == "all") out.push_back(l);
    for (const auto& [head, l] : overrides_)
      if (head == name) out.push_back(l);
  }

  /// Layers of a file run without the all./<run>. overrides.
  std::vector<Layer> layers_of(const std::string& name, bool) {
    std::vector<Layer> out;
    const Layer root{&doc_, file_, true};
    if (const toml::table* d = subtable(root, "defaults", "study file")) {
      for (auto&& [k, v] : *d)
        if (k.str() == "name" || k.str() == "extends")
          throw ConfigError(fmt::format("{}: [defaults]: \"{}\" belongs in a [[run]]", where(root, k.source()), k.str()));
      out.push_back({d, file_, true});
    }
    for (const auto& [head, l] : overrides_)
      if (head == "defaults") out.push_back(l);
    // extends chain, oldest ancestor first
    std::vector<const toml::table*> chain;
    std::set<std::string> seen;
    std::string cur = name;
    while (true) {
      if (!seen.insert(cur).second)
        throw ConfigError(fmt::format("{}: run \"{}\": extends forms a cycle", run_location(name), name));
      const toml::table* t = run_tables_.at(cur);
      chain.push_back(t);
      const toml::node* e = t->get("extends");
      if (!e) break;
      const Layer l{t, file_, true};
      if (!e->is_string()) throw ConfigError(fmt::format("{}: extends must be a run name", where(l, e->source())));
      const std::string parent = e->as_string()->get();
      if (!run_tables_.count(parent)) {
        const std::string near = nearest_name(parent, run_order_);
        throw ConfigError(fmt::format("{}: run \"{}\": extends = \"{}\" is not a run of this study{}; runs: {}",
                                      where(l, e->source()), cur, parent,
                                      near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), join(run_order_)));
      }
      cur = parent;
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) out.push_back({*it, file_, true});
    return out;
  }

  /// The effective value of a run key ("plant.kc0_N_per_m", "step_s", ...) in a resolved run.
  static const ParamValue* effective_value(const RunConfig& rc, const std::string& key) {
    const auto dot = key.find('.');
    const ComponentConfig* c = &rc.settings_config;
    std::string name = key;
    if (dot != std::string::npos) {
      const std::string head = key.substr(0, dot);
      name = key.substr(dot + 1);
      if (const std::size_t f = filter_index(head); f > 0) {
        if (f > rc.filters.size()) return nullptr;
        c = &rc.filters[f - 1];
      } else if (head == "plant") c = &rc.plant;
      else if (head == "actuator") c = &rc.actuator;
      else if (head == "controller") c = &rc.controller;
      else if (head == "sensor") c = &rc.sensor_config;
      else if (head == "saturation") c = &rc.saturation_config;
      else return nullptr;
    }
    auto it = c->effective.find(name);
    return it == c->effective.end() ? nullptr : &it->second;
  }

  /// N for "filterN" (N ≥ 1), else 0: sweep keys "filterN.<key>" set a parameter of the N-th
  /// filter of the chain (numbered from 1, as in Bode figures).
  static std::size_t filter_index(const std::string& head) {
    if (head.size() < 7 || head.rfind("filter", 0) != 0) return 0;
    std::size_t n = 0;
    for (std::size_t i = 6; i < head.size(); ++i) {
      if (head[i] < '0' || head[i] > '9' || n > 1000) return 0;
      n = 10 * n + static_cast<std::size_t>(head[i] - '0');
    }
    return n;
  }

  /// `filters = [...]` for a case: the base run's filters as given, with `overrides` (per filter
  /// number, key → TOML value text) applied.
  static std::string filters_line(const RunConfig& base, const std::map<std::size_t, std::map<std::string, std::string>>& overrides) {
    std::string line = "filters = [";
    for (std::size_t i = 0; i < base.filters.size(); ++i) {
      const ComponentConfig& f = base.filters[i];
      std::map<std::string, std::string> kv;
      for (const auto& [k, v] : f.params) kv[k] = to_string(v);
      if (auto o = overrides.find(i + 1); o != overrides.end())
        for (const auto& [k, v] : o->second) kv[k] = v;
      line += fmt::format("{}{{ type = \"{}\"", i ? ", " : "", f.type);
      for (const auto& [k, v] : kv) line += fmt::format(", {} = {}", k, v);
      line += " }";
    }
    return line + "]\n";
  }

  /// A number of a sweep table (integer or float), or an error naming where it is.
  static double sweep_number(const Layer& root, const toml::node& n, const std::string& ctx, const std::string& what) {
    if (auto i = n.as_integer()) return static_cast<double>(i->get());
    if (auto d = n.as_floating_point(); d && std::isfinite(d->get())) return d->get();
    throw ConfigError(fmt::format("{}: {}: {} = {} must be a finite number", where(root, n.source()), ctx, what, node_text(n)));
  }

  /// random = { "<key>" = { <dist> = ..., group = "..." }, ... } of a [[sweep]].
  std::vector<RandomParam> read_random(const Layer& root, const toml::node& r, const std::string& ctx) {
    if (!r.is_table() || r.as_table()->empty())
      throw ConfigError(fmt::format("{}: {}: random must be a table of key = {{ distribution }}, e.g. "
                                    "random = {{ \"plant.kc0_N_per_m\" = {{ uniform_rel = 0.2 }} }}",
                                    where(root, r.source()), ctx));
    std::vector<RandomParam> out;
    const auto& dists = random_distribution_names();
    for (auto&& [k, v] : *r.as_table()) {
      RandomParam p;
      p.key = std::string(k.str());
      const std::string kctx = fmt::format("{}: random.\"{}\"", ctx, p.key);
      if (!v.is_table())
        throw ConfigError(fmt::format("{}: {} must be a table such as {{ uniform_rel = 0.2 }} (distributions: {})",
                                      where(root, v.source()), kctx, join(dists)));
      std::vector<std::string> allowed = dists;
      allowed.push_back("group");
      check_keys(root, *v.as_table(), kctx, allowed);
      for (auto&& [dk, dv] : *v.as_table()) {
        const std::string d(dk.str());
        if (d == "group") {
          if (!dv.is_string() || dv.as_string()->get().empty())
            throw ConfigError(fmt::format("{}: {}: group = {} must be a non-empty string", where(root, dv.source()), kctx, node_text(dv)));
          p.group = dv.as_string()->get();
          continue;
        }
        if (!p.dist.empty())
          throw ConfigError(fmt::format("{}: {}: two distributions ({} and {}); give one", where(root, dk.source()), kctx, p.dist, d));
        p.dist = d;
        const std::string loc = where(root, dv.source());
        if (d == "uniform_rel" || d == "normal_rel") {
          p.a = sweep_number(root, dv, kctx, d);
          const double hi = d == "uniform_rel" ? 1.0 : 0.5;
          if (!(p.a >= 0.0 && p.a < hi))
            throw ConfigError(fmt::format("{}: {}: {} = {} must be in [0, {}) (a relative spread: 0.2 = ±20 %)", loc, kctx, d,
                                          node_text(dv), hi));
        } else {
          const toml::array* a = dv.as_array();
          if (!a || a->size() != 2)
            throw ConfigError(fmt::format("{}: {}: {} = {} must be a list of two numbers, {}", loc, kctx, d, node_text(dv),
                                          d == "normal" ? "[mean, standard deviation]" : "[low, high]"));
          p.a = sweep_number(root, (*a)[0], kctx, d + "[0]");
          p.b = sweep_number(root, (*a)[1], kctx, d + "[1]");
          if (d == "normal" && !(p.b >= 0.0))
            throw ConfigError(fmt::format("{}: {}: normal = {}: the standard deviation must be >= 0", loc, kctx, node_text(dv)));
          if (d != "normal" && !(p.a <= p.b))
            throw ConfigError(fmt::format("{}: {}: {} = {}: low must be <= high", loc, kctx, d, node_text(dv)));
          if (d == "integers" && ((*a)[0].as_integer() == nullptr || (*a)[1].as_integer() == nullptr))
            throw ConfigError(fmt::format("{}: {}: integers = {} must be two integers [low, high]", loc, kctx, node_text(dv)));
        }
      }
      if (p.dist.empty())
        throw ConfigError(fmt::format("{}: {}: no distribution; give one of: {}", where(root, v.source()), kctx, join(dists)));
      out.push_back(std::move(p));
    }
    return out;
  }

  void read_sweeps(Study& st) {
    const toml::node* sw = doc_.get("sweep");
    if (!sw) return;
    const Layer root{&doc_, file_, true};
    if (!sw->is_array_of_tables())
      throw ConfigError(fmt::format("{}: sweep must be an array of tables ([[sweep]])", where(root, sw->source())));
    for (const auto& n : *sw->as_array()) {
      const toml::table& t = *n.as_table();
      check_keys(root, t, "[[sweep]]", {"name", "base", "bases", "grid", "random", "draws", "common_random_numbers",
                                        "signals", "select", "stats", "allow_failures"});
      SweepConfig sc;
      sc.name = get_string(root, t, "name", "[[sweep]]", true);
      const std::string ctx = fmt::format("sweep \"{}\"", sc.name);
      if (sc.name.empty() || sc.name.find_first_of("/\\. \t") != std::string::npos)
        throw ConfigError(fmt::format("{}: {}: name must be non-empty without '/', '\\', '.' or spaces", where(root, t.source()), ctx));
      const Getter get{root, t, ctx};
      if (t.get("base") && t.get("bases"))
        throw ConfigError(fmt::format("{}: {}: give base (one run) or bases (a list of runs), not both", where(root, t.source()), ctx));
      if (t.get("bases")) {
        sc.bases = get.strs("bases", true);
        if (sc.bases.empty())
          throw ConfigError(fmt::format("{}: {}: bases must be a non-empty list of [[run]] names", get.loc(t.get("bases")), ctx));
      } else {
        sc.bases = {get_string(root, t, "base", ctx, true)};
      }
      const toml::node* base_node = t.get("bases") ? t.get("bases") : t.get("base");
      std::set<std::string> seen_bases;
      for (const auto& b : sc.bases) {
        if (!run_tables_.count(b)) {
          const std::string near = nearest_name(b, run_order_);
          throw ConfigError(fmt::format("{}: {}: {} = \"{}\" is not a [[run]] of this study{}; runs: {}", where(root, base_node->source()),
                                        ctx, t.get("bases") ? "bases" : "base", b,
                                        near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), join(run_order_)));
        }
        if (!seen_bases.insert(b).second)
          throw ConfigError(fmt::format("{}: {}: bases lists \"{}\" twice", where(root, base_node->source()), ctx, b));
      }
      sc.base = sc.bases.front();
      sc.select = get_string(root, t, "select", ctx, false);
      auto flag = [&](const char* key, bool& into) {
        if (const toml::node* f = t.get(key)) {
          if (!f->is_boolean())
            throw ConfigError(fmt::format("{}: {}: {} = {} must be true or false", where(root, f->source()), ctx, key, node_text(*f)));
          into = f->as_boolean()->get();
        }
      };
      flag("allow_failures", sc.allow_failures);
      flag("signals", sc.signals);
      flag("common_random_numbers", sc.common_random_numbers);
      auto check_metric = [&](const std::string& m, const toml::node* where_node, const char* key) {
        require_metric(m, where(root, where_node->source()), ctx, key);
      };
      if (!sc.select.empty()) check_metric(sc.select, t.get("select"), "select");
      sc.stats = get.strs("stats", false);
      for (const auto& m : sc.stats) check_metric(m, t.get("stats"), "stats");

      // grid: the Cartesian product, in the TOML library's (alphabetical) key order.
      const toml::node* g = t.get("grid");
      const toml::node* rnd = t.get("random");
      if (!g && !rnd)
        throw ConfigError(fmt::format("{}: {}: a sweep needs a grid (grid = {{ \"controller.V\" = [1000, 3000] }}) and/or "
                                      "random draws (random = {{ ... }} with draws = N)", where(root, t.source()), ctx));
      std::vector<std::vector<std::string>> toml_values, shown;
      if (g) {
        if (!g->is_table() || g->as_table()->empty())
          throw ConfigError(fmt::format("{}: {}: grid must be a table of key = [values], e.g. grid = {{ \"controller.V\" = [1000, 3000] }}",
                                        where(root, g->source()), ctx));
        for (auto&& [k, v] : *g->as_table()) {
          sc.keys.emplace_back(k.str());
          if (!v.is_array() || v.as_array()->empty())
            throw ConfigError(fmt::format("{}: {}: grid.\"{}\" must be a non-empty list of values", where(root, v.source()), ctx, k.str()));
          toml_values.emplace_back();
          shown.emplace_back();
          for (const auto& e : *v.as_array()) {
            std::ostringstream os;
            e.visit([&](auto&& x) {
              if constexpr (toml::is_table<decltype(x)> || toml::is_array<decltype(x)>) os << "";
              else os << x;
            });
            if (os.str().empty())
              throw ConfigError(fmt::format("{}: {}: grid.\"{}\" values must be numbers, strings or booleans", where(root, v.source()), ctx, k.str()));
            toml_values.back().push_back(os.str());
            shown.back().push_back(to_string(to_param(e, where(root, e.source()), ctx, std::string(k.str()))));
          }
        }
      }
      sc.grid_keys = sc.keys.size();
      if (rnd) {
        sc.random = read_random(root, *rnd, ctx);
        for (const auto& p : sc.random) {
          if (std::find(sc.keys.begin(), sc.keys.end(), p.key) != sc.keys.end())
            throw ConfigError(fmt::format("{}: {}: \"{}\" is both a grid key and a random key", where(root, rnd->source()), ctx, p.key));
          sc.keys.push_back(p.key);
        }
        const toml::node* d = t.get("draws");
        if (!d || !d->as_integer() || d->as_integer()->get() < 1 || d->as_integer()->get() > 100000)
          throw ConfigError(fmt::format("{}: {}: draws = {} must be an integer in [1, 100000] (the random draws per base run "
                                        "and grid point)", where(root, d ? d->source() : t.source()), ctx, d ? node_text(*d) : "(missing)"));
        sc.draws = d->as_integer()->get();
      } else if (const toml::node* d = t.get("draws")) {
        throw ConfigError(fmt::format("{}: {}: draws = {} needs a random table of the keys to draw", where(root, d->source()), ctx, node_text(*d)));
      }
      std::size_t grid_cases = 1;
      for (const auto& v : toml_values) grid_cases *= v.size();
      const std::size_t per_base = grid_cases * static_cast<std::size_t>(std::max<std::int64_t>(sc.draws, 1));
      const std::size_t cases = per_base * sc.bases.size();
      if (per_base > 100000 || cases > 100000)
        throw ConfigError(fmt::format("{}: {}: {} cases is more than 100000", where(root, t.source()), ctx,
                                      per_base > 100000 ? per_base : cases));

      // The base runs, resolved when a key needs them: the values of the relative random keys,
      // and the filter chains that filterN.<key> keys modify.
      std::vector<std::optional<RunConfig>> base_rc(sc.bases.size());
      auto base_run = [&](std::size_t b) -> const RunConfig& {
        if (!base_rc[b]) base_rc[b] = resolve_run(sc.bases[b]);
        return *base_rc[b];
      };
      for (std::size_t k = 0; k < sc.keys.size(); ++k) {
        const auto dot = sc.keys[k].find('.');
        const std::size_t f = dot == std::string::npos ? 0 : filter_index(sc.keys[k].substr(0, dot));
        if (f == 0) continue;
        for (std::size_t b = 0; b < sc.bases.size(); ++b)
          if (f > base_run(b).filters.size())
            throw ConfigError(fmt::format("{}: {}: key \"{}\": base run \"{}\" has {} filter(s){}",
                                          where(root, (k < sc.grid_keys ? g : rnd)->source()), ctx, sc.keys[k], sc.bases[b],
                                          base_run(b).filters.size(),
                                          base_run(b).filters.empty() ? std::string(" and takes no filterN keys")
                                                                      : fmt::format(" (keys filter1.<key> … filter{}.<key>)",
                                                                                    base_run(b).filters.size())));
      }
      std::vector<std::vector<double>> base_values(sc.bases.size());
      for (std::size_t b = 0; b < sc.bases.size(); ++b)
        for (const auto& p : sc.random) {
          double v = 0.0;
          if (p.dist == "uniform_rel" || p.dist == "normal_rel") {
            const RunConfig& rc = base_run(b);
            const ParamValue* pv = effective_value(rc, p.key);
            if (!pv || !std::holds_alternative<double>(*pv))
              throw ConfigError(fmt::format("{}: {}: random.\"{}\" = {{ {} }} needs a real parameter of the base run \"{}\"; {}",
                                            where(root, rnd->source()), ctx, p.key, p.dist, sc.bases[b],
                                            pv ? "this one is not a real number" : "the run has no such key (keys look like plant.kc0_N_per_m or step_s)"));
            v = std::get<double>(*pv);
          }
          base_values[b].push_back(v);
        }

      for (std::size_t c = 0; c < cases; ++c) {
        const std::size_t draws = static_cast<std::size_t>(std::max<std::int64_t>(sc.draws, 1));
        const std::size_t b = c / per_base, gpt = (c % per_base) / draws, d = c % draws;
        std::string text, label;
        std::vector<std::string> row;
        std::map<std::size_t, std::map<std::string, std::string>> filter_overrides;
        auto set_key = [&](const std::string& key, const std::string& value) {
          const auto dot = key.find('.');
          const std::size_t f = dot == std::string::npos ? 0 : filter_index(key.substr(0, dot));
          if (f > 0) filter_overrides[f][key.substr(dot + 1)] = value;
          else text += key + " = " + value + "\n";
        };
        std::vector<std::size_t> pick(sc.grid_keys);
        std::size_t rest = gpt;
        for (std::size_t k = sc.grid_keys; k-- > 0;) {  // the last grid key varies fastest
          pick[k] = rest % toml_values[k].size();
          rest /= toml_values[k].size();
        }
        for (std::size_t k = 0; k < sc.grid_keys; ++k) {
          set_key(sc.keys[k], toml_values[k][pick[k]]);
          row.push_back(shown[k][pick[k]]);
        }
        for (std::size_t r = 0; r < sc.random.size(); ++r) {
          RandomParam p = sc.random[r];
          p.base_value = base_values[b][r];
          const double v = draw_random(p, st.seed, sc.name, sc.common_random_numbers ? d : c);
          const std::string vt = p.dist == "integers" ? fmt::format("{}", static_cast<std::int64_t>(v)) : fmt::format("{}", v);
          set_key(p.key, vt);
          row.push_back(vt);
        }
        if (!filter_overrides.empty()) text += filters_line(base_run(b), filter_overrides);
        if (sc.bases.size() > 1) label = "base = " + sc.bases[b];
        if (sc.draws > 0) label += fmt::format("{}draw {}", label.empty() ? "" : ", ", d);
        for (std::size_t k = 0; k < sc.keys.size(); ++k) label += (label.empty() ? "" : ", ") + sc.keys[k] + " = " + row[k];
        const std::string run_name = fmt::format("{}_{:03}", sc.name, c);
        if (run_tables_.count(run_name) || generated_.count(run_name))
          throw ConfigError(fmt::format("{}: {}: generated run name \"{}\" is already taken", where(root, t.source()), ctx, run_name));
        toml::table layer_table;
        try {
          layer_table = toml::parse(text);
        } catch (const toml::parse_error& e) {
          throw ConfigError(fmt::format("{}: {}: grid and random keys must be run keys such as \"controller.V\": {}",
                                        where(root, (g ? g : rnd)->source()), ctx, e.description()));
        }
        layer_table.insert_or_assign("description", fmt::format("{} case {}: {}", sc.name, c, label));
        sweep_tables_.push_back(std::make_unique<toml::table>(std::move(layer_table)));
        generated_[run_name] = {sc.bases[b],
                                Layer{sweep_tables_.back().get(),
                                      fmt::format("{} (sweep \"{}\", case {}: {})", where(root, (g ? g : rnd)->source()), sc.name, c, label),
                                      false},
                                sc.name};
        sweep_case_names_.push_back(run_name);
        sc.values.push_back(row);
        sc.case_base.push_back(b);
        sc.case_draw.push_back(static_cast<std::int64_t>(d));
      }
      st.sweeps.push_back(std::move(sc));
    }
  }

  RunConfig resolve_run(const std::string& name);
  const std::vector<ParamSpec>& component_specs(const std::string& kind, const std::string& type, const std::string& loc,
                                               const std::string& context);
  ComponentConfig read_filter(const Layer& l, const toml::node& n, const std::string& run, std::size_t index);
  ComponentConfig collect_component(const std::vector<Layer>& layers, const std::string& key, const std::string& run,
                                    const std::string& default_type, const std::string& kind);
  void read_figures(Study& st);
  void read_report(Study& st);

  std::string file_;
  const Catalog& catalog_;
  toml::table doc_;
  std::map<std::string, const toml::table*> run_tables_;
  std::vector<std::string> run_order_;
  std::vector<std::unique_ptr<toml::table>> override_tables_;
  std::vector<std::pair<std::string, Layer>> overrides_;
  const PreparedStudy* prepared_ = nullptr;
  struct Generated {
    std::string base;
    Layer layer;
    std::string sweep;
  };
  std::map<std::string, Generated> generated_;
  std::vector<std::unique_ptr<toml::table>> sweep_tables_;
  std::vector<std::string> sweep_case_names_;
};


const std::vector<ParamSpec>& Loader::component_specs(const std::string& kind, const std::string& type,
                                                      const std::string& loc, const std::string& context) {
  try {
    if (kind == "plant") return catalog_.plants.at(type).params;
    if (kind == "actuator") return catalog_.actuators.at(type).params;
    if (kind == "filter") return catalog_.filters.at(type).params;
    return catalog_.controllers.at(type).params;
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}: {}", loc, context, e.what()));
  }
}

ComponentConfig Loader::collect_component(const std::vector<Layer>& layers, const std::string& key,
                                          const std::string& run, const std::string& default_type,
                                          const std::string& kind) {
  const std::string context = fmt::format("run \"{}\", {}", run, key);
  // Layers without `type` add parameters to whatever type is in effect. A layer that changes an
  // explicitly set type to another discards the parameters set for the old one (after checking
  // them against it, so a typo there is still reported).
  std::set<std::string> skip{"type"};
  if (kind == "controller") skip.insert("sample_period_s");
  std::string type = default_type, type_loc = run_location(run);
  bool explicit_type = false;
  std::vector<std::size_t> included;
  auto check_against = [&](const std::string& ty, const std::string& loc, const std::vector<std::size_t>& idx) {
    ComponentConfig scratch;
    const auto& specs = component_specs(kind, ty, loc, context);
    for (std::size_t i : idx)
      collect_into(scratch, layers[i], *subtable(layers[i], key, context), specs, fmt::format("{} ({})", context, ty), ty, skip);
  };
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const toml::table* t = subtable(layers[i], key, fmt::format("run \"{}\"", run));
    if (!t) continue;
    if (const toml::node* n = t->get("type")) {
      if (!n->is_string())
        throw ConfigError(fmt::format("{}: {}: type = {} must be a string (a {} name)", where(layers[i], n->source()),
                                      context, node_text(*n), kind));
      const std::string v = n->as_string()->get();
      if (explicit_type && v != type) {
        check_against(type, type_loc, included);
        included.clear();
      }
      type = v;
      explicit_type = true;
      type_loc = where(layers[i], n->source());
    }
    included.push_back(i);
  }
  if (type.empty())
    throw ConfigError(fmt::format("{}: {}: missing [{}] table with type = \"<{} name>\"", run_location(run), context, key, kind));
  const auto& specs = component_specs(kind, type, type_loc, context);
  ComponentConfig c;
  c.type = type;
  for (std::size_t i : included)
    collect_into(c, layers[i], *subtable(layers[i], key, context), specs, fmt::format("{} ({})", context, type), type, skip);
  if (c.table_location.empty()) c.table_location = type_loc;
  c.effective = effective_params(specs, c.params);
  return c;
}

ComponentConfig Loader::read_filter(const Layer& l, const toml::node& n, const std::string& run, std::size_t index) {
  const std::string context = fmt::format("run \"{}\", filters[{}]", run, index + 1);
  if (!n.is_table())
    throw ConfigError(fmt::format("{}: {}: each filter must be a table such as {{ type = \"integrator\" }}",
                                  where(l, n.source()), context));
  const toml::table& t = *n.as_table();
  ComponentConfig c;
  c.type = get_string(l, t, "type", context, true);
  const auto& specs = component_specs("filter", c.type, where(l, t.source()), context);
  collect_into(c, l, t, specs, fmt::format("{} ({})", context, c.type), c.type, {"type"});
  c.effective = effective_params(specs, c.params);
  return c;
}

RunConfig Loader::resolve_run(const std::string& name) {
  const std::vector<Layer> layers = layers_of(name);
  const std::string context = fmt::format("run \"{}\"", name);
  RunConfig rc;
  rc.name = name;
  if (auto g = generated_.find(name); g != generated_.end()) rc.sweep = g->second.sweep;
  for (const auto& l : layers) {
    if (l.table->get("description")) rc.description = get_string(l, *l.table, "description", context, false);
    if (l.table->get("paper")) rc.paper = get_string(l, *l.table, "paper", context, false);
  }
  // Run settings: the top-level keys of every layer except the component tables.
  rc.settings_config.type = "run";
  const std::set<std::string> special(kRunSpecialKeys.begin(), kRunSpecialKeys.end());
  for (const auto& l : layers) collect_into(rc.settings_config, l, *l.table, RunSettings::schema().specs(), context, "run", special);
  rc.settings_config.table_location = run_location(name);
  rc.settings = RunSettings::schema().from_map(rc.settings_config.params);
  rc.settings_config.effective = RunSettings::schema().to_map(rc.settings);

  rc.plant = collect_component(layers, "plant", name, "", "plant");
  rc.actuator = collect_component(layers, "actuator", name, "ideal_gain", "actuator");
  rc.controller = collect_component(layers, "controller", name, "", "controller");
  for (const auto& l : layers) {
    const toml::table* t = subtable(l, "controller", context);
    if (!t) continue;
    if (const toml::node* n = t->get("sample_period_s")) {
      const std::string loc = where(l, n->source());
      double v = -1.0;
      if (auto d = n->as_floating_point()) v = d->get();
      else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
      if (!(v >= 0.0) || !std::isfinite(v))
        throw ConfigError(fmt::format("{}: {}, controller: sample_period_s = {} must be >= 0 (s); 0 means every step",
                                      loc, context, node_text(*n)));
      rc.controller_slot.sample_period_s = v;
      rc.controller.locations["sample_period_s"] = loc;
    }
  }
  const Layer* filter_layer = nullptr;
  const toml::node* filter_node = nullptr;
  for (const auto& l : layers)
    if (const toml::node* n = l.table->get("filters")) filter_layer = &l, filter_node = n;
  if (filter_node) {
    if (!filter_node->is_array())
      throw ConfigError(fmt::format("{}: {}: filters must be a list of tables, e.g. filters = [{{ type = \"integrator\" }}]",
                                    where(*filter_layer, filter_node->source()), context));
    std::size_t i = 0;
    for (const auto& f : *filter_node->as_array()) rc.filters.push_back(read_filter(*filter_layer, f, name, i++));
  }
  auto fixed = [&](const char* key, const std::vector<ParamSpec>& specs) {
    ComponentConfig c;
    c.type = key;
    for (const auto& l : layers)
      if (const toml::table* t = subtable(l, key, context)) collect_into(c, l, *t, specs, context + ", " + key, key, {});
    if (c.table_location.empty()) c.table_location = run_location(name);
    c.effective = effective_params(specs, c.params);
    return c;
  };
  rc.sensor_config = fixed("sensor", SensorParams::schema().specs());
  rc.sensor = SensorParams::schema().from_map(rc.sensor_config.params);
  rc.saturation_config = fixed("saturation", SaturationParams::schema().specs());
  rc.saturation = SaturationParams::schema().from_map(rc.saturation_config.params);
  return rc;
}

namespace {

bool safe_file_name(const std::string& s) {
  return !s.empty() && s.find_first_of("/\\ \t.") == std::string::npos;
}

}  // namespace

void Loader::read_figures(Study& st) {
  const toml::node* figs = doc_.get("figure");
  if (!figs) return;
  const Layer root{&doc_, file_, true};
  if (!figs->is_array_of_tables())
    throw ConfigError(fmt::format("{}: figure must be an array of tables ([[figure]])", where(root, figs->source())));
  std::set<std::string> names;
  for (const auto& n : *figs->as_array()) {
    const toml::table& t = *n.as_table();
    Getter g{root, t, "[[figure]]"};
    FigureConfig f;
    f.name = g.str("name", true);
    g.context = fmt::format("figure \"{}\"", f.name);
    if (!safe_file_name(f.name))
      throw ConfigError(fmt::format("{}: {}: name must be non-empty without '/', '\\', '.' or spaces", g.loc(&n), g.context));
    if (!names.insert(f.name).second) throw ConfigError(fmt::format("{}: {}: a figure with this name already exists", g.loc(&n), g.context));
    f.kind = g.str("kind", false, "time");
    f.title = g.str("title", false);
    auto run_index = [&](const std::string& r, const toml::node* where_node) -> std::size_t {
      for (std::size_t i = 0; i < st.runs.size(); ++i)
        if (st.runs[i].name == r) return i;
      const std::string near = nearest_name(r, run_order_);
      throw ConfigError(fmt::format("{}: {}: \"{}\" is not a run of this study{}; runs: {}", g.loc(where_node), g.context, r,
                                    near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), join(run_order_)));
    };
    if (f.kind == "time") {
      check_keys(root, t, g.context, {"name", "kind", "title", "runs", "signals", "lower_signals", "lower_runs", "ylabel", "lower_ylabel", "yrange", "xrange"});
      f.runs = g.strs("runs", true);
      f.signals = g.strs("signals", true);
      f.lower_signals = g.strs("lower_signals", false);
      f.lower_runs = g.node("lower_runs") ? g.strs("lower_runs", true) : f.runs;
      for (const auto& lr : f.lower_runs)
        if (std::find(f.runs.begin(), f.runs.end(), lr) == f.runs.end())
          throw ConfigError(fmt::format("{}: {}: lower_runs: \"{}\" is not one of the figure's runs", g.loc(g.node("lower_runs")), g.context, lr));
      f.ylabel = g.str("ylabel", false);
      f.lower_ylabel = g.str("lower_ylabel", false);
      f.yrange = g.pair("yrange");
      f.xrange = g.pair("xrange");
      if (f.runs.empty() || f.signals.empty())
        throw ConfigError(fmt::format("{}: {}: runs and signals must not be empty", g.loc(&n), g.context));
      auto check_signals = [&](const std::vector<std::string>& runs, const std::vector<std::string>& sigs, const char* key) {
        for (const auto& r : runs) {
          if (!st.runs[run_index(r, g.node("runs"))].write_signals)
            throw ConfigError(fmt::format("{}: {}: run \"{}\" is a case of sweep \"{}\", which writes no signals (signals = false)",
                                          g.loc(g.node("runs")), g.context, r, st.runs[run_index(r, g.node("runs"))].sweep));
          const auto cols = prepared_->simulators[run_index(r, g.node("runs"))].signal_names();
          for (const auto& sname : sigs)
            if (std::find(cols.begin(), cols.end(), sname) == cols.end()) {
              const std::string near = nearest_name(sname, cols);
              throw ConfigError(fmt::format("{}: {}: {}: run \"{}\" records no signal \"{}\"{}; it records: {}", g.loc(g.node(key)),
                                            g.context, key, r, sname, near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near),
                                            join(cols)));
            }
        }
      };
      check_signals(f.runs, f.signals, "signals");
      check_signals(f.lower_runs, f.lower_signals, "lower_signals");
    } else if (f.kind == "bode") {
      check_keys(root, t, g.context, {"name", "kind", "title", "run", "curves", "labels", "omega_min_rad_s", "omega_max_rad_s"});
      f.run = g.str("run", true);
      const RunConfig& rc = st.runs[run_index(f.run, g.node("run"))];
      const toml::node* cn = g.node("curves");
      if (!cn || !cn->is_array() || cn->as_array()->empty())
        throw ConfigError(fmt::format("{}: {}: curves must be a non-empty list of block lists, e.g. [[\"actuator\"]]", g.loc(cn), g.context));
      std::vector<std::string> blocks{"actuator"};
      for (std::size_t i = 0; i < rc.filters.size(); ++i) blocks.push_back(fmt::format("filter{}", i + 1));
      for (const auto& c : *cn->as_array()) {
        std::vector<std::string> curve;
        if (c.is_array())
          for (const auto& b : *c.as_array()) {
            if (!b.is_string())
              throw ConfigError(fmt::format("{}: {}: curves: {} is not a block name", g.loc(cn), g.context, node_text(b)));
            curve.push_back(b.as_string()->get());
          }
        if (curve.empty())
          throw ConfigError(fmt::format("{}: {}: each curve must be a non-empty list of block names ({})", g.loc(cn), g.context, join(blocks)));
        for (const auto& b : curve)
          if (std::find(blocks.begin(), blocks.end(), b) == blocks.end())
            throw ConfigError(fmt::format("{}: {}: run \"{}\" has no block \"{}\"; blocks: {}", g.loc(cn), g.context, f.run, b, join(blocks)));
        f.curves.push_back(curve);
      }
      f.labels = g.strs("labels", false);
      if (!f.labels.empty() && f.labels.size() != f.curves.size())
        throw ConfigError(fmt::format("{}: {}: labels must have one entry per curve ({})", g.loc(g.node("labels")), g.context, f.curves.size()));
      f.omega_min_rad_s = g.num("omega_min_rad_s", 1.0, Range::positive());
      f.omega_max_rad_s = g.num("omega_max_rad_s", 1e4, Range::positive());
      if (!(f.omega_min_rad_s < f.omega_max_rad_s))
        throw ConfigError(fmt::format("{}: {}: omega_min_rad_s must be < omega_max_rad_s", g.loc(&n), g.context));
    } else if (f.kind == "sweep_map" || f.kind == "sweep_box") {
      const bool map = f.kind == "sweep_map";
      check_keys(root, t, g.context,
                 map ? std::vector<std::string>{"name", "kind", "title", "sweep", "x", "y", "x_scale", "xlabel", "ylabel", "logscale_y"}
                     : std::vector<std::string>{"name", "kind", "title", "sweep", "y", "ylabel", "logscale_y"});
      f.sweep = g.str("sweep", true);
      const SweepConfig* sc = nullptr;
      std::vector<std::string> sweep_names;
      for (const auto& s : st.sweeps) {
        sweep_names.push_back(s.name);
        if (s.name == f.sweep) sc = &s;
      }
      if (!sc)
        throw ConfigError(fmt::format("{}: {}: sweep = \"{}\" is not a sweep of this study; sweeps: {}", g.loc(g.node("sweep")),
                                      g.context, f.sweep, sweep_names.empty() ? "(none)" : join(sweep_names)));
      f.y = g.str("y", true);
      require_metric(f.y, g.loc(g.node("y")), g.context, "y");
      if (map) {
        f.x = g.str("x", true);
        const auto k = std::find(sc->keys.begin(), sc->keys.end(), f.x);
        if (k == sc->keys.end())
          throw ConfigError(fmt::format("{}: {}: x = \"{}\" is not a key of sweep \"{}\"; its keys: {}", g.loc(g.node("x")), g.context,
                                        f.x, sc->name, join(sc->keys)));
        for (const auto& row : sc->values) {
          const std::string& v = row[static_cast<std::size_t>(k - sc->keys.begin())];
          char* end = nullptr;
          std::strtod(v.c_str(), &end);
          if (v.empty() || *end != '\0')
            throw ConfigError(fmt::format("{}: {}: x = \"{}\" takes the value {}, which is not a number", g.loc(g.node("x")), g.context, f.x, v));
        }
        f.x_scale = g.num("x_scale", 1.0, Range::positive());
        f.xlabel = g.str("xlabel", false, f.x);
      }
      f.ylabel = g.str("ylabel", false);
      if (const toml::node* ly = g.node("logscale_y")) {
        if (!ly->is_boolean())
          throw ConfigError(fmt::format("{}: {}: logscale_y = {} must be true or false", g.loc(ly), g.context, node_text(*ly)));
        f.logscale_y = ly->as_boolean()->get();
      }
    } else {
      throw ConfigError(fmt::format("{}: {}: kind = \"{}\" must be one of: time, bode, sweep_map, sweep_box", g.loc(g.node("kind")), g.context, f.kind));
    }
    st.figures.push_back(std::move(f));
  }
}

void Loader::read_report(Study& st) {
  const Layer root{&doc_, file_, true};
  const toml::table* r = subtable(root, "report", "study file");
  const std::vector<std::string>& names = metric_names();
  st.report.metrics = {"max_abs_error", "rms_error", "mean_force", "std_force", "min_force", "max_force",
                       "contact_loss_fraction"};
  if (!r) return;
  check_keys(root, *r, "[report]", {"title", "file", "metrics", "convergence"});
  Getter g{root, *r, "[report]"};
  st.report.title = g.str("title", false);
  st.report.file = g.str("file", false, "report.md");
  if (st.report.file.empty() || st.report.file.find_first_of("/\\") != std::string::npos || st.report.file == "summary.json")
    throw ConfigError(fmt::format("{}: [report]: file = \"{}\" must be a plain file name other than summary.json",
                                  g.loc(g.node("file")), st.report.file));
  if (g.node("metrics")) st.report.metrics = g.strs("metrics", true);
  for (const auto& m : st.report.metrics)
    if (!find_metric(m)) {
      const std::string near = nearest_name(m, names);
      throw ConfigError(fmt::format("{}: [report]: unknown metric \"{}\"{}; metrics: {}", g.loc(g.node("metrics")), m,
                                    near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), join(names)));
    }
  if (const toml::node* c = g.node("convergence")) {
    if (!c->is_array_of_tables())
      throw ConfigError(fmt::format("{}: [report]: convergence must be an array of tables ([[report.convergence]])", g.loc(c)));
    for (const auto& e : *c->as_array()) {
      const toml::table& t = *e.as_table();
      check_keys(root, t, "[[report.convergence]]", {"runs", "sweep", "metric", "title", "reference", "signal", "figure"});
      Getter cg{root, t, "[[report.convergence]]"};
      ConvergenceConfig cc;
      cc.runs = cg.strs("runs", false);
      cc.sweep = cg.str("sweep", false);
      if (!cc.sweep.empty()) {
        const SweepConfig* sc = nullptr;
        for (const auto& s : st.sweeps)
          if (s.name == cc.sweep) sc = &s;
        if (!sc) throw ConfigError(fmt::format("{}: [[report.convergence]]: sweep = \"{}\" is not a sweep of this study", cg.loc(cg.node("sweep")), cc.sweep));
        for (std::size_t i : sc->runs) cc.runs.push_back(st.runs[i].name);
      }
      cc.metric = cg.str("metric", false, "max_abs_error");
      cc.title = cg.str("title", false);
      cc.reference = cg.str("reference", false);
      cc.signal = cg.str("signal", false, "y");
      cc.figure = cg.str("figure", false);
      if (!cc.figure.empty() && !safe_file_name(cc.figure))
        throw ConfigError(fmt::format("{}: [[report.convergence]]: figure = \"{}\" must be a plain name", cg.loc(cg.node("figure")), cc.figure));
      if (!cc.reference.empty()) {
        if (!run_tables_.count(cc.reference) && !generated_.count(cc.reference))
          throw ConfigError(fmt::format("{}: [[report.convergence]]: reference = \"{}\" is not a run", cg.loc(cg.node("reference")), cc.reference));
        std::vector<std::string> with_ref = cc.runs;
        with_ref.push_back(cc.reference);
        for (const auto& rn : with_ref)
          for (std::size_t i = 0; i < st.runs.size(); ++i)
            if (st.runs[i].name == rn) {
              const auto cols = prepared_->simulators[i].signal_names();
              if (std::find(cols.begin(), cols.end(), cc.signal) == cols.end())
                throw ConfigError(fmt::format("{}: [[report.convergence]]: run \"{}\" records no signal \"{}\"", cg.loc(cg.node("signal")), rn, cc.signal));
            }
      }
      if (cc.runs.size() < 2) throw ConfigError(fmt::format("{}: [[report.convergence]]: runs needs at least two runs", cg.loc(&e)));
      for (const auto& rn : cc.runs)
        if (!run_tables_.count(rn) && !generated_.count(rn))
          throw ConfigError(fmt::format("{}: [[report.convergence]]: \"{}\" is not a run; runs: {}", cg.loc(cg.node("runs")), rn, join(run_order_)));
      if (!find_metric(cc.metric))
        throw ConfigError(fmt::format("{}: [[report.convergence]]: unknown metric \"{}\"", cg.loc(cg.node("metric")), cc.metric));
      st.report.convergence.push_back(std::move(cc));
    }
  }
}

}  // namespace

std::vector<std::filesystem::path> study_plugins(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> out;
  try {
    const toml::table doc = toml::parse_file(file.string());
    if (const toml::array* a = doc["study"]["plugins"].as_array())
      for (const auto& e : *a)
        if (const auto* s = e.as_string()) {
          std::filesystem::path p(s->get());
          out.push_back(p.is_absolute() ? p : file.parent_path() / p);
        }
  } catch (const toml::parse_error&) {
  }
  return out;
}

ClosedLoop build_loop(const RunConfig& rc, const Catalog& catalog) {
  ClosedLoop loop;
  loop.plant = catalog.plants.create(rc.plant.type, rc.plant.params);
  loop.actuator = catalog.actuators.create(rc.actuator.type, rc.actuator.params);
  for (const auto& f : rc.filters) loop.filters.push_back(catalog.filters.create(f.type, f.params));
  loop.controller = catalog.controllers.create(rc.controller.type, rc.controller.params);
  loop.controller_slot.sample_period_s = rc.controller_slot.sample_period_s;
  loop.saturation = Saturation(rc.saturation);
  loop.sensor = Sensor(rc.sensor);
  return loop;
}

PreparedStudy load_study(const std::filesystem::path& file, const Catalog& catalog,
                         const std::vector<std::string>& overrides) {
  Loader loader(file, catalog, overrides);
  return loader.load();
}

PreparedStudy load_study_text(const std::string& text, const std::string& source_name, const Catalog& catalog,
                              const std::vector<std::string>& overrides) {
  Loader loader(source_name, catalog, overrides, &text);
  return loader.load();
}

}  // namespace vsclab
