#include "sweeps/sweep_cases.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <variant>

#include "study/case_layer.h"
#include "study/run_key.h"
#include "study/toml_reader.h"
#include "sweeps/sweep_config.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/sweep_random.h"

namespace vsclab::loader {
namespace {

/// The base runs of a sweep, resolved when a key needs them.
class BaseRuns {
 public:
  BaseRuns(const std::vector<std::string>& names, const ResolveRun& resolve)
      : names_(names), resolve_(resolve), runs_(names.size()) {}
  const RunConfig& operator[](std::size_t b) {
    if (!runs_[b]) runs_[b] = resolve_(names_[b]);
    return *runs_[b];
  }

 private:
  std::vector<std::string> names_;
  const ResolveRun& resolve_;
  std::vector<std::optional<RunConfig>> runs_;
};

std::string context(const SweepTable& s) { return fmt::format("sweep \"{}\"", s.config.name); }

/// Refuses a filterN.<key> key for a base run with fewer than N filters.
void check_filter_keys(const SweepTable& s, BaseRuns& bases) {
  const SweepConfig& sc = s.config;
  for (std::size_t k = 0; k < sc.keys.size(); ++k) {
    const std::size_t f = filter_of_key(sc.keys[k]);
    if (f == 0) continue;
    for (std::size_t b = 0; b < sc.bases.size(); ++b) {
      const std::size_t n = bases[b].filters.size();
      if (f <= n) continue;
      throw ConfigError(
          fmt::format("{}: {}: key \"{}\": base run \"{}\" has {} filter(s){}",
                      k < sc.grid_keys ? s.grid_location : s.random_location, context(s),
                      sc.keys[k], sc.bases[b], n,
                      n == 0 ? std::string(" and takes no filterN keys")
                             : fmt::format(" (keys filter1.<key> … filter{}.<key>)", n)));
    }
  }
}

/// Per base run, the value in it of each random key with a relative distribution (0 for the
/// others).
std::vector<std::vector<double>> relative_base_values(const SweepTable& s, BaseRuns& bases) {
  const SweepConfig& sc = s.config;
  std::vector<std::vector<double>> out(sc.bases.size());
  for (std::size_t b = 0; b < sc.bases.size(); ++b)
    for (const auto& p : sc.random) {
      double v = 0.0;
      if (p.dist == "uniform_rel" || p.dist == "normal_rel") {
        const ParamValue* pv = effective_value(bases[b], p.key);
        if (!pv || !std::holds_alternative<double>(*pv))
          throw ConfigError(fmt::format(
              "{}: {}: random.\"{}\" = {{ {} }} needs a real parameter of the base run \"{}\"; {}",
              s.random_location, context(s), p.key, p.dist, sc.bases[b],
              pv ? "this one is not a real number"
                 : "the run has no such key (keys look like plant.kc0_N_per_m or step_s)"));
        v = std::get<double>(*pv);
        RandomParam at_base = p;
        at_base.base_value = v;
        if (const std::string why = truncation_problem(at_base); !why.empty())
          throw ConfigError(fmt::format(
              "{}: {}: random.\"{}\": the truncated normal cannot be drawn for the base run "
              "\"{}\" ({} = {}): {}",
              s.random_location, context(s), p.key, sc.bases[b], p.key, v, why));
      }
      out[b].push_back(v);
    }
  return out;
}

/// "base = vsc2, draw 3, plant.v_max_m_s = 30, ...": what makes a case, for its description.
std::string case_label(const SweepConfig& sc, std::size_t b, std::size_t d,
                       const std::vector<std::string>& row) {
  std::string label;
  if (sc.bases.size() > 1) label = "base = " + sc.bases[b];
  if (sc.draws > 0) label += fmt::format("{}draw {}", label.empty() ? "" : ", ", d);
  for (std::size_t k = 0; k < sc.keys.size(); ++k)
    label += (label.empty() ? "" : ", ") + sc.keys[k] + " = " + row[k];
  return label;
}

/// Case c of the sweep: base b, grid point g and draw d with c = (b·G + g)·D + d. Appends its
/// values as text to `row`.
GeneratedRun make_case(const SweepTable& s, std::size_t c, BaseRuns& bases,
                       const std::vector<std::vector<double>>& base_values,
                       std::vector<std::string>& row) {
  const SweepConfig& sc = s.config;
  const std::size_t b = c / s.per_base, d = c % s.draws;
  CaseLayer layer(s.keys_location(), context(s), "grid and random keys", "the sweep");
  std::vector<std::size_t> pick(sc.grid_keys);
  std::size_t rest = (c % s.per_base) / s.draws;
  for (std::size_t k = sc.grid_keys; k-- > 0;) {  // the last grid key varies fastest
    pick[k] = rest % s.grid[k].size();
    rest /= s.grid[k].size();
  }
  for (std::size_t k = 0; k < sc.grid_keys; ++k) {
    layer.set(sc.keys[k], *s.grid[k][pick[k]]);
    row.push_back(s.shown[k][pick[k]]);
  }
  for (std::size_t r = 0; r < sc.random.size(); ++r) {
    RandomParam p = sc.random[r];
    p.base_value = base_values[b][r];
    const double v = draw_random(p, sc.seed, sc.stream_name(), sc.common_random_numbers ? d : c);
    if (p.dist == "integers") {
      const auto i = static_cast<std::int64_t>(v);
      layer.set(p.key, toml::value<std::int64_t>(i));
      row.push_back(fmt::format("{}", i));
    } else {
      layer.set(p.key, toml::value<double>(v));
      row.push_back(fmt::format("{}", v));
    }
  }
  GeneratedRun out;
  if (layer.sets_filters()) out.resolved = layer.filter_chain(bases[b]);
  out.table = layer.take();
  const std::string label = case_label(sc, b, d, row);
  out.table.insert_or_assign("description", fmt::format("{} case {}: {}", sc.name, c, label));
  out.name = fmt::format("{}_{:03}", sc.name, c);
  out.base = sc.bases[b];
  out.sweep = sc.name;
  out.origin = fmt::format("{} (sweep \"{}\", case {}: {})", s.keys_location(), sc.name, c, label);
  return out;
}

/// Adds the cases of one sweep to `file` and records them in the sweep's configuration.
void add_cases(StudyFile& file, SweepTable& s, BaseRuns& bases) {
  SweepConfig& sc = s.config;
  const auto base_values = relative_base_values(s, bases);
  for (std::size_t c = 0; c < s.cases; ++c) {
    std::vector<std::string> row;
    GeneratedRun run = make_case(s, c, bases, base_values, row);
    if (file.has_run(run.name))
      throw ConfigError(fmt::format("{}: {}: generated run name \"{}\" is already taken",
                                    s.location, context(s), run.name));
    file.add_generated(std::move(run));
    sc.values.push_back(std::move(row));
    sc.case_base.push_back(c / s.per_base);
    sc.case_draw.push_back(static_cast<std::int64_t>(c % s.draws));
  }
}

}  // namespace

std::vector<SweepConfig> read_sweeps(StudyFile& file, std::uint64_t seed,
                                     const ResolveRun& resolve) {
  const Layer& root = file.root();
  const toml::node* sw = root.table->get("sweep");
  if (!sw) return {};
  if (!sw->is_array_of_tables())
    throw ConfigError(
        fmt::format("{}: sweep must be an array of tables ([[sweep]])", root.where(*sw)));
  std::vector<SweepConfig> out;
  for (const auto& n : *sw->as_array()) {
    SweepTable s = read_sweep_table(file, *n.as_table());
    BaseRuns bases(s.config.bases, resolve);
    check_filter_keys(s, bases);
    if (!s.config.own_seed) s.config.seed = seed;
    add_cases(file, s, bases);
    out.push_back(std::move(s.config));
  }
  return out;
}

}  // namespace vsclab::loader
