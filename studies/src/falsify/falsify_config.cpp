#include "falsify/falsify_config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "certify/specification_config.h"
#include "study/metric_set.h"
#include "study/run_key.h"
#include "study/study_file.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

const std::vector<std::string> kFalsifiers = {"cmaes", "de", "random"};

const SweepConfig& find_sweep(const TableReader& get, const std::string& name, const Study& st) {
  std::vector<std::string> names;
  for (const auto& sc : st.sweeps) {
    if (sc.name == name) return sc;
    names.push_back(sc.name);
  }
  throw ConfigError(fmt::format(
      "{}: {}: sweep = \"{}\" must name a [[sweep]] of the study (its random keys span the "
      "box){}; sweeps: {}",
      get.loc(get.node("sweep")), get.context(), name, did_you_mean(name, names),
      names.empty() ? "(none)" : join(names)));
}

/// The base run: `base`, one of the sweep's bases (default: its only one).
std::string read_base(const TableReader& get, const SweepConfig& sc) {
  if (!get.node("base") && sc.bases.size() > 1)
    throw ConfigError(fmt::format(
        "{}: {}: the sweep \"{}\" has several bases ({}): name the design under test with "
        "base = \"...\"",
        get.loc(nullptr), get.context(), sc.name, join(sc.bases)));
  const std::string base = get.str("base", false, sc.bases.front());
  if (std::find(sc.bases.begin(), sc.bases.end(), base) == sc.bases.end())
    throw ConfigError(
        fmt::format("{}: {}: base = \"{}\" is not a base run of the sweep \"{}\"{}; "
                    "its bases: {}",
                    get.loc(get.node("base")), get.context(), base, sc.name,
                    did_you_mean(base, sc.bases), join(sc.bases)));
  return base;
}

/// The box: each random key of the sweep, bounded (a normal needs both min and max).
void read_box(const TableReader& get, const SweepConfig& sc, const RunConfig& base,
              FalsifyConfig& fc) {
  if (sc.grid_keys > 0)
    throw ConfigError(fmt::format(
        "{}: {}: the sweep \"{}\" has grid keys ({}): a grid is chosen, not drawn, so it spans "
        "no box; falsify over a sweep with random keys only",
        get.loc(get.node("sweep")), get.context(), sc.name, sc.keys.front()));
  for (const RandomParam& p : sc.random) {
    const bool normal = p.dist == "normal" || p.dist == "normal_rel";
    if (normal && !(std::isfinite(p.min) && std::isfinite(p.max)))
      throw ConfigError(fmt::format(
          "{}: {}: random key \"{}\" of sweep \"{}\" is a normal without both min and max: it "
          "has no bounded box to search (give it min and max)",
          get.loc(get.node("sweep")), get.context(), p.key, sc.name));
    FalsifyKey k{p, 0};
    if (p.dist == "uniform_rel" || p.dist == "normal_rel") {
      const ParamValue* v = effective_value(base, p.key);
      k.param.base_value = v && std::holds_alternative<double>(*v) ? std::get<double>(*v) : 0.0;
    }
    const std::string group = p.group.empty() ? p.key : p.group;
    const auto at = std::find(fc.dimensions.begin(), fc.dimensions.end(), group);
    k.dimension = static_cast<std::size_t>(at - fc.dimensions.begin());
    if (at == fc.dimensions.end()) fc.dimensions.push_back(group);
    fc.keys.push_back(k);
  }
}

/// What is maximised: `maximize = "<metric>"` or `specification = "<name>"`, exactly one.
void read_objective(const TableReader& get, const PreparedStudy& ps, const SweepConfig& sc,
                    FalsifyConfig& fc) {
  const bool has_metric = get.node("maximize") != nullptr;
  if (has_metric == (get.node("specification") != nullptr))
    throw ConfigError(fmt::format(
        "{}: {}: give exactly one of maximize = \"<metric>\" (the metric's largest value is "
        "sought) and specification = \"<name>\" (its least robustness is sought)",
        get.loc(nullptr), get.context()));
  if (has_metric) {
    fc.metric = get.str("maximize", true);
    require_metric(MetricSet(ps, sc.runs), fc.metric, get.loc(get.node("maximize")), get.context(),
                   "maximize", fmt::format("the cases of sweep \"{}\"", sc.name));
    return;
  }
  fc.specification = static_cast<int>(read_specification_on(get, ps, sc));
}

void read_search(const TableReader& get, FalsifyConfig& fc, std::uint64_t study_seed) {
  fc.optimizer = get.str("optimizer", false, fc.optimizer);
  if (std::find(kFalsifiers.begin(), kFalsifiers.end(), fc.optimizer) == kFalsifiers.end())
    throw ConfigError(fmt::format("{}: {}: optimizer = \"{}\" is not a falsifier{}; falsifiers: {}",
                                  get.loc(get.node("optimizer")), get.context(), fc.optimizer,
                                  did_you_mean(fc.optimizer, kFalsifiers), join(kFalsifiers)));
  const bool population = fc.optimizer != "random";
  fc.batch = static_cast<std::size_t>(get.whole("batch", 10, population ? 5 : 1, 4096));
  fc.budget = static_cast<std::size_t>(get.whole("budget", 100, 1, 1000000));
  fc.seed = static_cast<std::uint64_t>(
      get.whole("seed", static_cast<std::int64_t>(study_seed & 0x7fffffffffffffff), 0,
                std::numeric_limits<std::int64_t>::max()));
  fc.baseline = get.flag("baseline", population) && population;
}

FalsifyConfig read_falsify(const StudyFile& file, const toml::table& t, const PreparedStudy& ps) {
  const Layer& root = file.root();
  check_keys(root, t, "[[falsify]]",
             {"name", "sweep", "base", "maximize", "specification", "optimizer", "budget", "batch",
              "seed", "baseline"});
  TableReader get(root, t, "[[falsify]]");
  FalsifyConfig fc;
  fc.location = get.loc(nullptr);
  fc.name = get.file_name("name", "it names a folder");
  get.set_context(fmt::format("falsify \"{}\"", fc.name));
  fc.sweep = get.str("sweep", true);
  const SweepConfig& sc = find_sweep(get, fc.sweep, ps.study);
  fc.base = read_base(get, sc);
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i)
    if (ps.study.runs[i].name == fc.base) fc.base_run = i;
  read_box(get, sc, ps.study.runs[fc.base_run], fc);
  read_objective(get, ps, sc, fc);
  read_search(get, fc, ps.study.seed);
  return fc;
}

}  // namespace

std::vector<FalsifyConfig> read_falsifies(const StudyFile& file, const PreparedStudy& ps) {
  std::vector<FalsifyConfig> out;
  const toml::node* n = file.root().table->get("falsify");
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw ConfigError(
        fmt::format("{}: falsify must be an array of tables: [[falsify]]", file.root().where(*n)));
  for (const auto& e : *a) {
    out.push_back(read_falsify(file, *e.as_table(), ps));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].name == out.back().name)
        throw ConfigError(
            fmt::format("{}: [[falsify]]: name = \"{}\" is already used by another [[falsify]]",
                        out.back().location, out.back().name));
  }
  return out;
}

}  // namespace vsclab::loader
