#include "analyze/analysis_config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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

}  // namespace

AnalysisConfig read_analysis_config(const std::string& file, const PreparedStudy& ps) {
  const loader::StudyFile sf(file, nullptr, {});
  AnalysisConfig c;
  c.location = file;
  const toml::table* t = sf.root().subtable("analysis", "study file");
  if (!t) return c;
  loader::check_keys(sf.root(), *t, kTable,
                     {"runs", "sweeps", "omega_min_rad_s", "omega_max_rad_s", "points",
                      "sampled_orbits", "max_half_period", "bode_points"});
  const loader::TableReader g(sf.root(), *t, kTable);
  c.location = g.loc(nullptr);
  c.runs = named_runs(g, ps);
  c.runs_given = g.node("runs") || g.node("sweeps");
  if (c.runs_given && c.runs.empty())
    throw ConfigError(fmt::format("{}: {}: runs and sweeps name no run", c.location, kTable));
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
  c.bode_points = whole(g, "bode_points", c.bode_points, 0, 1000000);
  return c;
}

}  // namespace vsclab
