#include "tune/tune_config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <variant>

#include "falsify/falsify_config.h"
#include "study/metric_set.h"
#include "study/run_key.h"
#include "study/study_file.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

const std::vector<std::string> kOptimizers = {"cmaes", "de", "pso", "nsga2", "random"};

/// The sweep called `name` (its index), or a ConfigError naming the file's sweeps.
std::size_t sweep_index(const TableReader& get, std::string_view key, const std::string& name,
                        const Study& st) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < st.sweeps.size(); ++i) {
    if (st.sweeps[i].name == name) return i;
    names.push_back(st.sweeps[i].name);
  }
  throw ConfigError(fmt::format(
      "{}: {}: {} = \"{}\" must name a [[sweep]] of the study (its cases are the scenarios){}; "
      "sweeps: {}",
      get.loc(get.node(key)), get.context(), key, name, did_you_mean(name, names),
      names.empty() ? "(none)" : join(names)));
}

/// The validation sweep has the training sweep's definition: the same bases, keys and
/// distributions (`widened`: its own distributions, e.g. a widened box), another seed and at
/// least as many draws.
void check_validation(const TableReader& get, const SweepConfig& tr, const SweepConfig& va,
                      bool widened) {
  std::string why;
  bool same_random = tr.random.size() == va.random.size();
  for (std::size_t i = 0; same_random && i < tr.random.size(); ++i) {
    const RandomParam &a = tr.random[i], &b = va.random[i];
    same_random = a.key == b.key && a.dist == b.dist && a.group == b.group && a.a == b.a &&
                  a.b == b.b && a.min == b.min && a.max == b.max;
  }
  if (tr.bases != va.bases || tr.keys != va.keys || tr.grid_keys != va.grid_keys)
    why = "has other bases or keys than the training sweep";
  else if (!widened && (!same_random || tr.common_random_numbers != va.common_random_numbers))
    why = "draws its random keys from other distributions than the training sweep";
  else if (va.seed == tr.seed && !tr.random.empty())
    why = fmt::format("draws with the training sweep's seed ({}): give it its own `seed`", tr.seed);
  else if (va.runs.size() < tr.runs.size())
    why = fmt::format("has fewer cases ({}) than the training sweep ({})", va.runs.size(),
                      tr.runs.size());
  if (!why.empty())
    throw ConfigError(
        fmt::format("{}: {}: validation = \"{}\" {} (the validation set is the "
                    "training definition drawn with another seed; widened_validation = true "
                    "lets it draw the same keys from its own distributions)",
                    get.loc(get.node("validation")), get.context(), va.name, why));
}

/// The tables of an array key (an inline table alone counts as an array of one).
std::vector<const toml::table*> tables_of(const TableReader& get, std::string_view key,
                                          bool required) {
  const toml::node* n = get.node(key);
  std::vector<const toml::table*> out;
  if (!n) {
    if (required)
      throw ConfigError(
          fmt::format("{}: {}: missing key \"{}\"", get.loc(nullptr), get.context(), key));
    return out;
  }
  if (const toml::table* t = n->as_table()) return {t};
  const toml::array* a = n->as_array();
  if (a)
    for (const auto& e : *a)
      if (e.as_table()) out.push_back(e.as_table());
  if (!a || out.size() != a->size() || (required && out.empty()))
    throw ConfigError(
        fmt::format("{}: {}: {} = {} must be a{} array of tables such as "
                    "{{ metric = \"max_abs_error\", statistic = \"p95\" }}",
                    get.loc(n), get.context(), key, node_text(*n), required ? " non-empty" : "n"));
  return out;
}

ScenarioStatistic read_statistic(const Layer& root, const toml::table& t, const std::string& ctx,
                                 bool constraint) {
  std::vector<std::string> keys = {"metric", "statistic", "level"};
  keys.push_back(constraint ? "max" : "weight");
  check_keys(root, t, ctx, keys);
  const TableReader get(root, t, ctx);
  ScenarioStatistic s;
  s.location = get.loc(nullptr);
  s.metric = get.str("metric", true);
  s.statistic = get.str("statistic", false, "mean");
  const std::string& st = s.statistic;
  const bool pct = st.size() == 3 && st[0] == 'p' && std::isdigit(st[1]) && std::isdigit(st[2]);
  if (pct) s.level = std::stoi(st.substr(1)) / 100.0;
  if (!pct && st != "mean" && st != "median" && st != "max" && st != "min" && st != "cvar")
    throw ConfigError(fmt::format(
        "{}: {}: statistic = \"{}\" must be mean, median, max, min, pNN (a percentile, e.g. "
        "p95) or cvar (the mean of the worst 1 - level fraction)",
        get.loc(get.node("statistic")), ctx, st));
  if (st == "cvar")
    s.level = get.num("level", 0.9, Range{0.0, 1.0, false, true});
  else if (get.node("level"))
    throw ConfigError(fmt::format("{}: {}: level is the level of statistic = \"cvar\" only",
                                  get.loc(get.node("level")), ctx));
  if (constraint) {
    if (!get.node("max"))
      throw ConfigError(
          fmt::format("{}: {}: missing key \"max\" (the constraint is "
                      "statistic(metric) <= max)",
                      s.location, ctx));
    s.bound = get.num("max", 0.0, Range::any());
  } else {
    s.weight = get.num("weight", 1.0, Range::any());
  }
  return s;
}

/// The value of a variable's key in a base run: a real or an integer parameter.
double key_value(const TableReader& get, const std::string& key, const RunConfig& base,
                 bool& integer) {
  const ParamValue* pv = effective_value(base, key);
  if (pv && std::holds_alternative<double>(*pv)) return std::get<double>(*pv);
  if (pv && std::holds_alternative<std::int64_t>(*pv)) {
    integer = true;
    return static_cast<double>(std::get<std::int64_t>(*pv));
  }
  throw ConfigError(fmt::format(
      "{}: {}: variable \"{}\" must be a real or integer parameter of the base run \"{}\"; {}",
      get.loc(nullptr), get.context(), key, base.name,
      pv ? "this one is neither" : "the run has no such key (keys look like controller.V)"));
}

DesignVariable read_variable(const Layer& root, const toml::table& t, const std::string& ctx,
                             const SweepConfig& sc, const std::vector<std::string>& bases,
                             const PreparedStudy& ps) {
  check_keys(root, t, ctx, {"key", "min", "max", "scale", "integer"});
  TableReader get(root, t, ctx);
  DesignVariable v;
  v.key = get.str("key", true);
  v.location = get.loc(nullptr);
  get.set_context(fmt::format("{} \"{}\"", ctx, v.key));
  if (std::find(sc.keys.begin(), sc.keys.end(), v.key) != sc.keys.end())
    throw ConfigError(
        fmt::format("{}: {}: the key is a key of the training sweep \"{}\": a "
                    "scenario key cannot be a design variable",
                    get.loc(nullptr), get.context(), sc.name));
  if (!get.node("min") || !get.node("max"))
    throw ConfigError(fmt::format("{}: {}: a variable needs its bounds min and max",
                                  get.loc(nullptr), get.context()));
  v.min = get.num("min", 0.0, Range::any());
  v.max = get.num("max", 0.0, Range::any());
  if (!(v.min < v.max))
    throw ConfigError(fmt::format("{}: {}: the bounds min = {} and max = {} must satisfy min < max",
                                  get.loc(get.node("max")), get.context(), v.min, v.max));
  const std::string scale = get.str("scale", false, "linear");
  if (scale != "linear" && scale != "log")
    throw ConfigError(fmt::format("{}: {}: scale = \"{}\" must be \"linear\" or \"log\"",
                                  get.loc(get.node("scale")), get.context(), scale));
  v.log = scale == "log";
  if (v.log && v.min <= 0.0)
    throw ConfigError(fmt::format("{}: {}: scale = \"log\" needs min > 0 (min = {})",
                                  get.loc(get.node("min")), get.context(), v.min));
  for (const auto& base : bases)
    for (const auto& rc : ps.study.runs)
      if (rc.name == base) {
        bool is_int = false;
        const double x = key_value(get, v.key, rc, is_int);
        if (base == bases.front()) v.start = std::clamp(x, v.min, v.max);
        v.integer_param = v.integer_param || is_int;
      }
  v.integer = get.flag("integer", v.integer_param);
  if (v.integer_param && !v.integer)
    throw ConfigError(fmt::format("{}: {}: integer = false for an integer parameter",
                                  get.loc(get.node("integer")), get.context()));
  return v;
}

void read_terms(const Layer& root, const TableReader& get, TuneConfig& tc, const MetricSet& known) {
  const std::string what = fmt::format("the cases of sweep \"{}\"", tc.training);
  for (const toml::table* t : tables_of(get, "objective", true)) {
    tc.objective.push_back(read_statistic(root, *t, get.context() + ", objective", false));
    require_metric(known, tc.objective.back().metric, root.where(*t), get.context(),
                   "objective.metric", what);
  }
  for (const toml::table* t : tables_of(get, "constraints", false)) {
    tc.constraints.push_back(read_statistic(root, *t, get.context() + ", constraints", true));
    require_metric(known, tc.constraints.back().metric, root.where(*t), get.context(),
                   "constraints.metric", what);
  }
}

/// `compare`: named designs, each a value per variable key (in the variable's bounds).
void read_compare(const Layer& root, const TableReader& get, TuneConfig& tc) {
  if (get.node("compare") && tc.validation.empty())
    throw ConfigError(
        fmt::format("{}: {}: compare needs a validation sweep (the designs are "
                    "compared on it)",
                    get.loc(get.node("compare")), get.context()));
  std::vector<std::string> keys = {"name"};
  for (const auto& v : tc.variables) keys.push_back(v.key);
  for (const toml::table* t : tables_of(get, "compare", false)) {
    const std::string ctx = get.context() + ", compare";
    check_keys(root, *t, ctx, keys);
    const TableReader c(root, *t, ctx);
    NamedDesign d{c.str("name", true), {}};
    for (const auto& v : tc.variables)
      d.values.push_back(c.num(v.key, v.start, Range::closed(v.min, v.max)));
    tc.compare.push_back(std::move(d));
  }
}

void read_optimizer(const TableReader& get, TuneConfig& tc, std::uint64_t study_seed) {
  tc.optimizer = get.str("optimizer", false, tc.optimizer);
  if (std::find(kOptimizers.begin(), kOptimizers.end(), tc.optimizer) == kOptimizers.end())
    throw ConfigError(
        fmt::format("{}: {}: optimizer = \"{}\" is not an optimizer{}; optimizers: {}",
                    get.loc(get.node("optimizer")), get.context(), tc.optimizer,
                    did_you_mean(tc.optimizer, kOptimizers), join(kOptimizers)));
  const bool nsga2 = tc.optimizer == "nsga2", population = tc.optimizer != "random";
  tc.batch = static_cast<std::size_t>(get.whole("batch", 8, population ? 5 : 1, 4096));
  if (nsga2 && tc.batch % 4 != 0)
    throw ConfigError(fmt::format("{}: {}: batch = {} must be a multiple of 4 for nsga2",
                                  get.loc(get.node("batch")), get.context(), tc.batch));
  tc.budget = static_cast<std::size_t>(get.whole("budget", 100, 1, 1000000));
  tc.seed = static_cast<std::uint64_t>(
      get.whole("seed", static_cast<std::int64_t>(study_seed & 0x7fffffffffffffff), 0,
                std::numeric_limits<std::int64_t>::max()));
  tc.penalty = get.num("penalty", tc.penalty, Range::positive());
  if (nsga2 && tc.objective.size() < 2)
    throw ConfigError(
        fmt::format("{}: {}: optimizer = \"nsga2\" needs at least two objective "
                    "terms (each one an objective of the Pareto front)",
                    get.loc(get.node("objective")), get.context()));
}

/// `adversarial = { falsify = "...", rounds = N, budget = M }` (tune_config.h): a [[falsify]]
/// with a specification, whose design under test is a base run of the tune and whose box keys
/// are not design variables.
void read_adversarial(const StudyFile& file, const TableReader& get, TuneConfig& tc,
                      const PreparedStudy& ps) {
  const toml::node* n = get.node("adversarial");
  if (!n) return;
  const Layer& root = file.root();
  const std::string ctx = get.context() + ", adversarial";
  const toml::table* t = n->as_table();
  if (!t)
    throw ConfigError(fmt::format(
        "{}: {}: adversarial = {} must be a table such as {{ falsify = \"wide\", rounds = 4 }}",
        get.loc(n), get.context(), node_text(*n)));
  check_keys(root, *t, ctx, {"falsify", "rounds", "budget"});
  const TableReader a(root, *t, ctx);
  AdversarialConfig& ad = tc.adversarial;
  ad.location = a.loc(nullptr);
  const std::string name = a.str("falsify", true);
  const std::vector<FalsifyConfig> falsifies = read_falsifies(file, ps);
  std::vector<std::string> names;
  for (const auto& f : falsifies) names.push_back(f.name);
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw ConfigError(fmt::format(
        "{}: {}: falsify = \"{}\" must name a [[falsify]] of the study{}; falsify sections: {}",
        a.loc(a.node("falsify")), ctx, name, did_you_mean(name, names),
        names.empty() ? "(none)" : join(names)));
  ad.falsify_index = static_cast<std::size_t>(it - names.begin());
  const FalsifyConfig& fc = falsifies[ad.falsify_index];
  const std::string why =
      fc.specification < 0 ? "maximises a metric: adversarial tuning needs a specification (a "
                             "round without a violation ends it)"
      : std::find(tc.bases.begin(), tc.bases.end(), fc.base) == tc.bases.end()
          ? fmt::format("tests the base run \"{}\", which is not a base of the tune ({})", fc.base,
                        join(tc.bases))
          : std::string();
  if (!why.empty())
    throw ConfigError(
        fmt::format("{}: {}: falsify = \"{}\" {}", a.loc(a.node("falsify")), ctx, name, why));
  for (const FalsifyKey& k : fc.keys)
    for (const DesignVariable& v : tc.variables)
      if (k.param.key == v.key)
        throw ConfigError(fmt::format(
            "{}: {}: falsify = \"{}\" searches the design variable \"{}\" (a key of its box, "
            "sweep \"{}\"): the box's keys and the design's must differ",
            a.loc(a.node("falsify")), ctx, name, v.key, fc.sweep));
  if (tc.pareto())
    throw ConfigError(fmt::format(
        "{}: {}: optimizer = \"nsga2\" gives a front, not one design to falsify: adversarial "
        "tuning needs a single-objective optimizer",
        ad.location, ctx));
  ad.falsify = name;
  ad.rounds = static_cast<std::size_t>(a.whole("rounds", 4, 1, 100));
  ad.budget =
      static_cast<std::size_t>(a.whole("budget", static_cast<std::int64_t>(fc.budget), 1, 1000000));
}

/// The cases of `sc` whose base is one of `bases`.
std::vector<std::size_t> cases_of(const SweepConfig& sc, const std::vector<std::string>& bases) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < sc.runs.size(); ++c)
    if (std::find(bases.begin(), bases.end(), sc.bases[sc.case_base[c]]) != bases.end())
      out.push_back(sc.runs[c]);
  return out;
}

/// `bases` (default: the training sweep's), each a base of the training sweep; the scenarios.
void read_bases(const TableReader& get, TuneConfig& tc, const Study& st) {
  const SweepConfig& train = st.sweeps[tc.training_sweep];
  tc.bases = get.node("bases") ? get.strs("bases", true) : train.bases;
  for (const auto& b : tc.bases)
    if (std::find(train.bases.begin(), train.bases.end(), b) == train.bases.end())
      throw ConfigError(
          fmt::format("{}: {}: bases: \"{}\" is not a base run of the training "
                      "sweep \"{}\" (its bases: {})",
                      get.loc(get.node("bases")), get.context(), b, train.name, join(train.bases)));
  if (tc.bases.empty())
    throw ConfigError(fmt::format("{}: {}: bases = [] leaves no scenario",
                                  get.loc(get.node("bases")), get.context()));
  tc.training_runs = cases_of(train, tc.bases);
  if (!tc.validation.empty())
    tc.validation_runs = cases_of(st.sweeps[tc.validation_sweep], tc.bases);
}

TuneConfig read_tune(const StudyFile& file, const toml::table& t, const PreparedStudy& ps) {
  const Layer& root = file.root();
  check_keys(root, t, "[[tune]]",
             {"name", "training", "validation", "bases", "variables", "compare", "objective",
              "constraints", "penalty", "optimizer", "budget", "batch", "seed", "adversarial",
              "widened_validation"});
  TableReader get(root, t, "[[tune]]");
  TuneConfig tc;
  tc.location = get.loc(nullptr);
  tc.name = get.file_name("name", "it names a folder");
  get.set_context(fmt::format("tune \"{}\"", tc.name));
  const Study& st = ps.study;
  tc.training = get.str("training", true);
  tc.training_sweep = sweep_index(get, "training", tc.training, st);
  const SweepConfig& train = st.sweeps[tc.training_sweep];
  tc.validation = get.str("validation", false);
  tc.widened_validation = get.flag("widened_validation", false);
  if (tc.widened_validation && tc.validation.empty())
    throw ConfigError(fmt::format("{}: {}: widened_validation = true needs a validation sweep",
                                  get.loc(get.node("widened_validation")), get.context()));
  if (!tc.validation.empty()) {
    tc.validation_sweep = sweep_index(get, "validation", tc.validation, st);
    check_validation(get, train, st.sweeps[tc.validation_sweep], tc.widened_validation);
  }
  read_bases(get, tc, st);
  std::set<std::string> seen;
  for (const toml::table* v : tables_of(get, "variables", true)) {
    tc.variables.push_back(
        read_variable(root, *v, get.context() + ", variables", train, tc.bases, ps));
    if (!seen.insert(tc.variables.back().key).second)
      throw ConfigError(fmt::format("{}: {}: variable \"{}\" is given twice", root.where(*v),
                                    get.context(), tc.variables.back().key));
  }
  read_terms(root, get, tc, MetricSet(ps, tc.training_runs));
  read_compare(root, get, tc);
  read_optimizer(get, tc, st.seed);
  read_adversarial(file, get, tc, ps);
  for (const Specification& spec : st.specifications)
    if (!tc.validation.empty() &&
        std::find(spec.sweeps.begin(), spec.sweeps.end(), tc.validation) != spec.sweeps.end())
      tc.specifications.push_back(spec);
  return tc;
}

}  // namespace

std::vector<TuneConfig> read_tunes(const StudyFile& file, const PreparedStudy& ps) {
  std::vector<TuneConfig> out;
  const toml::node* n = file.root().table->get("tune");
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a)
    throw ConfigError(
        fmt::format("{}: tune must be an array of tables: [[tune]]", file.root().where(*n)));
  for (const auto& e : *a) {
    if (!e.as_table())
      throw ConfigError(fmt::format("{}: [[tune]] entries must be tables", file.root().where(e)));
    out.push_back(read_tune(file, *e.as_table(), ps));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].name == out.back().name)
        throw ConfigError(
            fmt::format("{}: [[tune]]: name = \"{}\" is already used by another "
                        "[[tune]]",
                        out.back().location, out.back().name));
  }
  return out;
}

}  // namespace vsclab::loader
