#include "study/figure_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "certify/specification_config.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {

namespace {

class FigureReader {
 public:
  FigureReader(const StudyFile& file, const PreparedStudy& ps) : file_(file), ps_(ps) {}

  FigureConfig read(const toml::table& t, std::set<std::string>& names) const;

 private:
  std::size_t run_index(const TableReader& g, const std::string& r, const toml::node* at) const;
  void check_signals(const TableReader& g, const std::vector<std::string>& runs,
                     const std::vector<std::string>& signals, const char* key) const;
  void read_time(const toml::table& t, const TableReader& g, FigureConfig& f) const;
  void read_lowpass(const TableReader& g, FigureConfig& f) const;
  void read_phase(const toml::table& t, const TableReader& g, FigureConfig& f) const;
  void read_bode(const toml::table& t, const TableReader& g, FigureConfig& f) const;
  void read_sweep_figure(const toml::table& t, const TableReader& g, FigureConfig& f) const;

  const StudyFile& file_;
  const PreparedStudy& ps_;
};

std::size_t FigureReader::run_index(const TableReader& g, const std::string& r,
                                    const toml::node* at) const {
  const auto& runs = ps_.study.runs;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].name == r) return i;
  const auto& names = file_.file_runs();
  throw ConfigError(fmt::format("{}: {}: \"{}\" is not a run of this study{}; runs: {}", g.loc(at),
                                g.context(), r, did_you_mean(r, names), join(names)));
}

void FigureReader::check_signals(const TableReader& g, const std::vector<std::string>& runs,
                                 const std::vector<std::string>& signals, const char* key) const {
  for (const auto& r : runs) {
    const std::size_t i = run_index(g, r, g.node("runs"));
    if (!ps_.study.runs[i].write_signals)
      throw ConfigError(fmt::format(
          "{}: {}: run \"{}\" is a case of sweep \"{}\", which writes no signals (signals = false)",
          g.loc(g.node("runs")), g.context(), r, ps_.study.runs[i].sweep));
    const auto cols = ps_.simulators[i].signal_names();
    for (const auto& name : signals)
      if (std::find(cols.begin(), cols.end(), name) == cols.end())
        throw ConfigError(fmt::format(
            "{}: {}: {}: run \"{}\" records no signal \"{}\"{}; it "
            "records: {}",
            g.loc(g.node(key)), g.context(), key, r, name, did_you_mean(name, cols), join(cols)));
  }
}

void FigureReader::read_time(const toml::table& t, const TableReader& g, FigureConfig& f) const {
  check_keys(file_.root(), t, g.context(),
             {"name", "kind", "title", "runs", "signals", "lower_signals", "lower_runs", "ylabel",
              "lower_ylabel", "yrange", "xrange", "lowpass", "lowpass_s"});
  f.runs = g.strs("runs", true);
  f.signals = g.strs("signals", true);
  f.lower_signals = g.strs("lower_signals", false);
  f.lower_runs = g.node("lower_runs") ? g.strs("lower_runs", true) : f.runs;
  for (const auto& lr : f.lower_runs)
    if (std::find(f.runs.begin(), f.runs.end(), lr) == f.runs.end())
      throw ConfigError(fmt::format("{}: {}: lower_runs: \"{}\" is not one of the figure's runs",
                                    g.loc(g.node("lower_runs")), g.context(), lr));
  f.ylabel = g.str("ylabel", false);
  f.lower_ylabel = g.str("lower_ylabel", false);
  f.yrange = g.pair("yrange");
  f.xrange = g.pair("xrange");
  if (f.runs.empty() || f.signals.empty())
    throw ConfigError(
        fmt::format("{}: {}: runs and signals must not be empty", g.loc(&t), g.context()));
  check_signals(g, f.runs, f.signals, "signals");
  check_signals(g, f.lower_runs, f.lower_signals, "lower_signals");
  read_lowpass(g, f);
}

/// `lowpass` (signals of every run) and `lowpass_s` (> 0) come together.
void FigureReader::read_lowpass(const TableReader& g, FigureConfig& f) const {
  const toml::node* signals = g.node("lowpass");
  const toml::node* tau = g.node("lowpass_s");
  if (!signals && !tau) return;
  if (!signals || !tau)
    throw ConfigError(fmt::format(
        "{}: {}: lowpass (the signals to filter) and lowpass_s (the filter's time constant) go "
        "together; {} is missing",
        g.loc(signals ? signals : tau), g.context(), signals ? "lowpass_s" : "lowpass"));
  f.lowpass = g.strs("lowpass", true);
  if (f.lowpass.empty())
    throw ConfigError(
        fmt::format("{}: {}: lowpass must name at least one signal", g.loc(signals), g.context()));
  check_signals(g, f.runs, f.lowpass, "lowpass");
  f.lowpass_s = g.num("lowpass_s", 0.0, Range::positive());
}

void FigureReader::read_phase(const toml::table& t, const TableReader& g, FigureConfig& f) const {
  check_keys(
      file_.root(), t, g.context(),
      {"name", "kind", "title", "runs", "x", "y", "line", "xlabel", "ylabel", "xrange", "yrange"});
  f.runs = g.strs("runs", true);
  if (f.runs.empty())
    throw ConfigError(
        fmt::format("{}: {}: runs must not be empty", g.loc(g.node("runs")), g.context()));
  f.x = g.str("x", true);
  f.y = g.str("y", true);
  check_signals(g, f.runs, {f.x}, "x");
  check_signals(g, f.runs, {f.y}, "y");
  f.xlabel = g.str("xlabel", false, f.x);
  f.ylabel = g.str("ylabel", false, f.y);
  f.xrange = g.pair("xrange");
  f.yrange = g.pair("yrange");
  const toml::node* line = g.node("line");
  if (!line) return;
  if (!line->is_table())
    throw ConfigError(fmt::format(
        "{}: {}: line = {} must be a table {{ slope = ..., intercept = ..., title = ... }}",
        g.loc(line), g.context(), node_text(*line)));
  const toml::table& lt = *line->as_table();
  const std::string context = g.context() + ", line";
  check_keys(file_.root(), lt, context, {"slope", "intercept", "title"});
  const TableReader l(file_.root(), lt, context);
  if (!l.node("slope"))
    throw ConfigError(
        fmt::format("{}: {}: missing required key \"slope\"", l.loc(nullptr), context));
  f.line = FigureLine{l.num("slope", 0.0, Range::any()), l.num("intercept", 0.0, Range::any()),
                      l.str("title", false)};
}

void FigureReader::read_bode(const toml::table& t, const TableReader& g, FigureConfig& f) const {
  check_keys(
      file_.root(), t, g.context(),
      {"name", "kind", "title", "run", "curves", "labels", "omega_min_rad_s", "omega_max_rad_s"});
  f.run = g.str("run", true);
  const RunConfig& rc = ps_.study.runs[run_index(g, f.run, g.node("run"))];
  const toml::node* cn = g.node("curves");
  if (!cn || !cn->is_array() || cn->as_array()->empty())
    throw ConfigError(
        fmt::format("{}: {}: curves must be a non-empty list of block lists, e.g. [[\"actuator\"]]",
                    g.loc(cn), g.context()));
  std::vector<std::string> blocks{"actuator"};
  for (std::size_t i = 0; i < rc.filters.size(); ++i)
    blocks.push_back(fmt::format("filter{}", i + 1));
  for (const auto& c : *cn->as_array()) {
    std::vector<std::string> curve;
    if (c.is_array())
      for (const auto& b : *c.as_array()) {
        if (!b.is_string())
          throw ConfigError(fmt::format("{}: {}: curves: {} is not a block name", g.loc(cn),
                                        g.context(), node_text(b)));
        curve.push_back(b.as_string()->get());
      }
    if (curve.empty())
      throw ConfigError(
          fmt::format("{}: {}: each curve must be a non-empty list of block names ({})", g.loc(cn),
                      g.context(), join(blocks)));
    for (const auto& b : curve)
      if (std::find(blocks.begin(), blocks.end(), b) == blocks.end())
        throw ConfigError(fmt::format("{}: {}: run \"{}\" has no block \"{}\"; blocks: {}",
                                      g.loc(cn), g.context(), f.run, b, join(blocks)));
    f.curves.push_back(curve);
  }
  f.labels = g.strs("labels", false);
  if (!f.labels.empty() && f.labels.size() != f.curves.size())
    throw ConfigError(fmt::format("{}: {}: labels must have one entry per curve ({})",
                                  g.loc(g.node("labels")), g.context(), f.curves.size()));
  f.omega_min_rad_s = g.num("omega_min_rad_s", 1.0, Range::positive());
  f.omega_max_rad_s = g.num("omega_max_rad_s", 1e4, Range::positive());
  if (!(f.omega_min_rad_s < f.omega_max_rad_s))
    throw ConfigError(
        fmt::format("{}: {}: omega_min_rad_s must be < omega_max_rad_s", g.loc(&t), g.context()));
}

/// The key of a sweep figure's axis `axis` ("x" or "y"): a key of the sweep whose every value is
/// a number; a sweep_grid's axes must be grid keys, with at least two values each.
std::string read_key_axis(const TableReader& g, const SweepConfig& sc, const char* axis,
                          bool grid_only) {
  const std::string key = g.str(axis, true);
  const auto k = std::find(sc.keys.begin(), sc.keys.end(), key);
  if (k == sc.keys.end())
    throw ConfigError(fmt::format("{}: {}: {} = \"{}\" is not a key of sweep \"{}\"; its keys: {}",
                                  g.loc(g.node(axis)), g.context(), axis, key, sc.name,
                                  join(sc.keys)));
  const auto ki = static_cast<std::size_t>(k - sc.keys.begin());
  if (grid_only && ki >= sc.grid_keys) {
    const std::vector<std::string> grid(
        sc.keys.begin(), sc.keys.begin() + static_cast<std::ptrdiff_t>(sc.grid_keys));
    throw ConfigError(
        fmt::format("{}: {}: {} = \"{}\" is a random key of sweep \"{}\"; a sweep_grid's axes are "
                    "grid keys: {}",
                    g.loc(g.node(axis)), g.context(), axis, key, sc.name,
                    grid.empty() ? "(none)" : join(grid)));
  }
  std::set<std::string> distinct;
  for (const auto& row : sc.values) {
    const std::string& v = row[ki];
    char* end = nullptr;
    std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0')
      throw ConfigError(fmt::format("{}: {}: {} = \"{}\" takes the value {}, which is not a number",
                                    g.loc(g.node(axis)), g.context(), axis, key, v));
    distinct.insert(v);
  }
  if (grid_only && distinct.size() < 2)
    throw ConfigError(
        fmt::format("{}: {}: {} = \"{}\" takes {} value(s) in sweep \"{}\"; a sweep_grid's axis "
                    "needs at least 2",
                    g.loc(g.node(axis)), g.context(), axis, key, distinct.size(), sc.name));
  return key;
}

/// The keys of a sweep_grid beyond those of every sweep figure: the axes, the base, the metric,
/// the statistic and the specification whose pass/fail region is drawn.
void read_grid_figure(const TableReader& g, const PreparedStudy& ps, const SweepConfig& sc,
                      FigureConfig& f) {
  f.x = read_key_axis(g, sc, "x", true);
  f.y = read_key_axis(g, sc, "y", true);
  if (f.x == f.y)
    throw ConfigError(fmt::format("{}: {}: x and y are the same key \"{}\"; a sweep_grid needs two",
                                  g.loc(g.node("y")), g.context(), f.y));
  f.z = g.str("z", true);
  require_metric(MetricSet(ps, sc.runs), f.z, g.loc(g.node("z")), g.context(), "z",
                 fmt::format("the cases of sweep \"{}\"", sc.name));
  f.base = g.str("base", sc.bases.size() > 1, sc.bases.front());
  if (std::find(sc.bases.begin(), sc.bases.end(), f.base) == sc.bases.end())
    throw ConfigError(
        fmt::format("{}: {}: base = \"{}\" is not a base of sweep \"{}\"; its bases: {}",
                    g.loc(g.node("base")), g.context(), f.base, sc.name, join(sc.bases)));
  f.statistic = g.str("statistic", false, "max");
  const std::vector<std::string> statistics{"max", "min", "median", "mean"};
  if (std::find(statistics.begin(), statistics.end(), f.statistic) == statistics.end())
    throw ConfigError(fmt::format("{}: {}: statistic = \"{}\" must be one of: {}",
                                  g.loc(g.node("statistic")), g.context(), f.statistic,
                                  join(statistics)));
  if (g.node("specification"))
    f.specification = ps.study.specifications[read_specification_on(g, ps, sc)].name;
  f.x_scale = g.num("x_scale", 1.0, Range::positive());
  f.y_scale = g.num("y_scale", 1.0, Range::positive());
  f.xlabel = g.str("xlabel", false, f.x);
  f.ylabel = g.str("ylabel", false, f.y);
  f.zlabel = g.str("zlabel", false);
  f.logscale_z = g.flag("logscale_z", false);
  f.zrange = g.pair("zrange");
  if (f.logscale_z && !f.zrange.empty() && !(f.zrange[0] > 0.0))
    throw ConfigError(fmt::format("{}: {}: zrange = [{}, {}] must be > 0 with logscale_z = true",
                                  g.loc(g.node("zrange")), g.context(), f.zrange[0], f.zrange[1]));
}

void FigureReader::read_sweep_figure(const toml::table& t, const TableReader& g,
                                     FigureConfig& f) const {
  const bool map = f.kind == "sweep_map";
  const bool grid = f.kind == "sweep_grid";
  check_keys(file_.root(), t, g.context(),
             grid
                 ? std::vector<std::string>{"name", "kind", "title", "sweep", "x", "y", "z", "base",
                                            "statistic", "specification", "x_scale", "y_scale",
                                            "xlabel", "ylabel", "zlabel", "logscale_z", "zrange"}
             : map ? std::vector<std::string>{"name", "kind", "title", "sweep", "x", "y", "x_scale",
                                              "xlabel", "ylabel", "logscale_y"}
                   : std::vector<std::string>{"name", "kind", "title", "sweep", "y", "ylabel",
                                              "logscale_y"});
  f.sweep = g.str("sweep", true);
  const SweepConfig* sc = nullptr;
  std::vector<std::string> sweep_names;
  for (const auto& s : ps_.study.sweeps) {
    sweep_names.push_back(s.name);
    if (s.name == f.sweep) sc = &s;
  }
  if (!sc)
    throw ConfigError(fmt::format("{}: {}: sweep = \"{}\" is not a sweep of this study; sweeps: {}",
                                  g.loc(g.node("sweep")), g.context(), f.sweep,
                                  sweep_names.empty() ? "(none)" : join(sweep_names)));
  if (grid) {
    read_grid_figure(g, ps_, *sc, f);
    return;
  }
  f.y = g.str("y", true);
  require_metric(MetricSet(ps_, sc->runs), f.y, g.loc(g.node("y")), g.context(), "y",
                 fmt::format("the cases of sweep \"{}\"", sc->name));
  if (map) {
    f.x = read_key_axis(g, *sc, "x", false);
    f.x_scale = g.num("x_scale", 1.0, Range::positive());
    f.xlabel = g.str("xlabel", false, f.x);
  }
  f.ylabel = g.str("ylabel", false);
  f.logscale_y = g.flag("logscale_y", f.logscale_y);
}

FigureConfig FigureReader::read(const toml::table& t, std::set<std::string>& names) const {
  TableReader g(file_.root(), t, "[[figure]]");
  FigureConfig f;
  f.name = g.file_name("name", "it names the figure's files");
  g.set_context(fmt::format("figure \"{}\"", f.name));
  if (!names.insert(f.name).second)
    throw ConfigError(fmt::format("{}: {}: name = \"{}\": a figure with this name already exists",
                                  g.loc(g.node("name")), g.context(), f.name));
  f.kind = g.str("kind", false, "time");
  f.title = g.str("title", false);
  if (f.kind == "time")
    read_time(t, g, f);
  else if (f.kind == "phase")
    read_phase(t, g, f);
  else if (f.kind == "bode")
    read_bode(t, g, f);
  else if (f.kind == "sweep_map" || f.kind == "sweep_box" || f.kind == "sweep_grid")
    read_sweep_figure(t, g, f);
  else
    throw ConfigError(fmt::format(
        "{}: {}: kind = \"{}\" must be one of: time, phase, bode, sweep_map, sweep_box, "
        "sweep_grid",
        g.loc(g.node("kind")), g.context(), f.kind));
  return f;
}

}  // namespace

std::vector<FigureConfig> read_figures(const StudyFile& file, const PreparedStudy& ps) {
  const toml::node* figs = file.root().table->get("figure");
  if (!figs) return {};
  if (!figs->is_array_of_tables())
    throw ConfigError(fmt::format("{}: figure must be an array of tables ([[figure]])",
                                  file.root().where(*figs)));
  const FigureReader reader(file, ps);
  std::set<std::string> names;
  std::vector<FigureConfig> out;
  for (const auto& n : *figs->as_array()) out.push_back(reader.read(*n.as_table(), names));
  return out;
}

}  // namespace vsclab::loader
