#include "analyze/analysis_config.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "analyze/run_analysis.h"
#include "study/study_file.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab {
namespace {

const char* const kTable = "[analysis]";

/// A whole number in [lo, hi] (`def` if absent).
int whole(const loader::TableReader& g, const char* key, int def, int lo, int hi) {
  const double v = g.num(key, def, Range::closed(lo, hi));
  if (v != std::floor(v))
    throw ConfigError(
        fmt::format("{}: {}: {} = {} must be a whole number", g.loc(g.node(key)), kTable, key, v));
  return static_cast<int>(v);
}

/// The index of `name` in `known`, the names of the study's `what`s listed under `key`.
std::size_t index_of(const loader::TableReader& g, const char* key, const std::string& name,
                     const std::vector<std::string>& known, const char* what) {
  const auto it = std::find(known.begin(), known.end(), name);
  if (it == known.end())
    throw ConfigError(fmt::format("{}: {}: {}: \"{}\" is not a {} of the study{}",
                                  g.loc(g.node(key)), kTable, key, name, what,
                                  loader::did_you_mean(name, known)));
  return static_cast<std::size_t>(it - known.begin());
}

/// The indices of the runs named in `runs` and of the cases of the sweeps in `sweeps`.
std::vector<std::size_t> named_runs(const loader::TableReader& g, const PreparedStudy& ps) {
  const Study& st = ps.study;
  std::vector<std::size_t> out;
  std::vector<std::string> run_names, sweep_names;
  for (const auto& r : st.runs) run_names.push_back(r.name);
  for (const auto& s : st.sweeps) sweep_names.push_back(s.name);
  for (const auto& name : g.strs("runs", false))
    out.push_back(index_of(g, "runs", name, run_names, "run"));
  for (const auto& name : g.strs("sweeps", false)) {
    const auto& cases = st.sweeps[index_of(g, "sweeps", name, sweep_names, "sweep")].runs;
    out.insert(out.end(), cases.begin(), cases.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

const std::vector<std::string> kKeys = {
    "runs",           "sweeps",          "omega_min_rad_s", "omega_max_rad_s", "points",
    "sampled_orbits", "max_half_period", "bode_points",     "shooting",        "long_run"};

/// The table {KEY = VALUE} of `--set analysis.KEY=VALUE`: VALUE read as a TOML value, else as
/// the string itself. Throws for a KEY that [analysis] does not have.
toml::table set_table(const std::string& text) {
  const std::string origin = "--set " + text;
  const auto eq = text.find('=');
  const std::string key = eq == std::string::npos ? "" : text.substr(9, eq - 9);
  if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
    throw ConfigError(fmt::format("{}: {}: unknown key \"{}\"; allowed keys: {}", origin, kTable,
                                  key, fmt::join(kKeys, ", ")));
  const std::string value = text.substr(eq + 1);
  toml::table out;
  try {
    const toml::table doc = toml::parse("value = " + value);
    if (const toml::node* v = doc.get("value"); v && doc.size() == 1) {
      out.insert(key, *v);
      return out;
    }
  } catch (const toml::parse_error&) {
  }
  out.insert(key, value);
  return out;
}

/// The configuration of one [analysis] table (see the header).
AnalysisConfig read_table(const loader::TableReader& g, const PreparedStudy& ps) {
  AnalysisConfig c;
  c.location = g.loc(nullptr);
  c.runs = named_runs(g, ps);
  c.runs_given = g.node("runs") || g.node("sweeps");
  if (c.runs_given && c.runs.empty())
    throw ConfigError(fmt::format("{}: {}: runs and sweeps name no run", c.location, kTable));
  // A run named here that the analysis cannot predict is a mistake in the table, for `vsclab
  // analyze` and for the report of `vsclab run` alike (which would otherwise leave it out).
  const char* key = g.node("runs") ? "runs" : "sweeps";
  for (const std::size_t i : c.runs)
    if (const auto why = no_describing_function(ps.simulators[i]))
      throw ConfigError(fmt::format(
          "{}: {}: {}: run \"{}\": {}; the analysis needs a law on sigma with one (smc1, vsc2, "
          "super_twisting, ...)",
          g.loc(g.node(key)), kTable, key, ps.study.runs[i].name, *why));
  analysis::FrequencyBand band;
  // Absent: 0, the default resolved per run (frequency_band.h).
  band.omega_min_rad_s = g.num("omega_min_rad_s", 0.0, Range::positive());
  band.omega_max_rad_s = g.num("omega_max_rad_s", 0.0, Range::positive());
  if (g.node("omega_min_rad_s") && g.node("omega_max_rad_s") &&
      !(band.omega_min_rad_s < band.omega_max_rad_s))
    throw ConfigError(fmt::format("{}: {}: omega_min_rad_s = {} must be below omega_max_rad_s = {}",
                                  g.loc(g.node("omega_min_rad_s")), kTable, band.omega_min_rad_s,
                                  band.omega_max_rad_s));
  band.points = whole(g, "points", band.points, 2, 1000000);
  c.options.balance.band = c.options.lprs.band = band;
  c.options.sampled = g.flag("sampled_orbits", true);
  c.options.sampled_orbit.max_half_period =
      whole(g, "max_half_period", c.options.sampled_orbit.max_half_period, 1, 100000);
  c.options.shooting = g.flag("shooting", true);
  c.options.long_run = g.flag("long_run", false);
  c.bode_points = whole(g, "bode_points", c.bode_points, 0, 1000000);
  return c;
}

}  // namespace

AnalysisConfig read_analysis_config(const std::string& file, const PreparedStudy& ps,
                                    const std::vector<std::string>& sets) {
  const loader::StudyFile sf(file, nullptr, {});
  const toml::table* file_table = sf.root().subtable("analysis", "study file");
  if (file_table) loader::check_keys(sf.root(), *file_table, kTable, kKeys);
  if (!file_table && sets.empty()) {
    AnalysisConfig c;
    c.location = file;
    return c;
  }
  // The file's table is read as it is (its errors name file:line:col), each override alone
  // (its errors name the option), then the file's table with every override applied (a later
  // one wins; a copied table keeps no line numbers, so only a clash between keys, e.g.
  // omega_min_rad_s above omega_max_rad_s, is reported there without them).
  std::string location = file;
  if (file_table) {
    const AnalysisConfig alone =
        read_table(loader::TableReader(sf.root(), *file_table, kTable), ps);
    if (sets.empty()) return alone;
    location = alone.location;
  }
  toml::table merged = file_table ? *file_table : toml::table{};
  for (const std::string& text : sets) {
    const toml::table one = set_table(text);
    const loader::Layer layer{&one, "--set " + text, false, ""};
    read_table(loader::TableReader(layer, one, kTable), ps);
    for (const auto& [key, value] : one) merged.insert_or_assign(key, value);
  }
  AnalysisConfig c = read_table(loader::TableReader(sf.root(), merged, kTable), ps);
  c.location = location;
  return c;
}

}  // namespace vsclab
