#include "certify/specification_config.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "study/metric_set.h"
#include "study/study_file.h"
#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

const char* const kExample = "{ metric = \"max_abs_error\", max = 5.0 }";

/// One entry of `require`: { metric, max | min, scale }.
SpecBound read_bound(const Layer& root, const toml::table& t, const std::string& ctx) {
  check_keys(root, t, ctx, {"metric", "max", "min", "scale"});
  const TableReader get(root, t, ctx);
  SpecBound b;
  b.location = get.loc(nullptr);
  b.metric = get.str("metric", true);
  const bool has_max = get.node("max") != nullptr, has_min = get.node("min") != nullptr;
  if (has_max == has_min)
    throw ConfigError(fmt::format(
        "{}: {}: an entry needs exactly one of max (metric <= max) and min (metric >= min), "
        "e.g. {}",
        b.location, ctx, kExample));
  b.upper = has_max;
  b.bound = get.num(has_max ? "max" : "min", 0.0, Range::any());
  if (!std::isfinite(b.bound))
    throw ConfigError(fmt::format("{}: {}: {} = {} must be finite",
                                  get.loc(get.node(has_max ? "max" : "min")), ctx,
                                  has_max ? "max" : "min", b.bound));
  const double def = b.bound != 0.0 ? std::abs(b.bound) : 1.0;
  b.scale = get.num("scale", def, Range::positive());
  if (!std::isfinite(b.scale))
    throw ConfigError(fmt::format("{}: {}: scale = {} must be a finite number > 0",
                                  get.loc(get.node("scale")), ctx, b.scale));
  return b;
}

/// `sweeps`: names of [[sweep]]s of the study (default: all of them); the cases they cover.
std::vector<std::size_t> read_sweeps(const TableReader& get, Specification& sp, const Study& st) {
  std::vector<std::string> names;
  for (const auto& sc : st.sweeps) names.push_back(sc.name);
  sp.sweeps = get.node("sweeps") ? get.strs("sweeps", true) : names;
  std::vector<std::size_t> runs;
  for (const auto& s : sp.sweeps) {
    const auto it = std::find_if(st.sweeps.begin(), st.sweeps.end(),
                                 [&](const SweepConfig& sc) { return sc.name == s; });
    if (it == st.sweeps.end())
      throw ConfigError(
          fmt::format("{}: {}: sweeps: \"{}\" is not a [[sweep]] of the study{}; sweeps: {}",
                      get.loc(get.node("sweeps")), get.context(), s, did_you_mean(s, names),
                      names.empty() ? "(none)" : join(names)));
    runs.insert(runs.end(), it->runs.begin(), it->runs.end());
  }
  if (st.sweeps.empty()) {  // checked on no sweep: its metrics must be the file's runs'
    runs.resize(st.runs.size());
    std::iota(runs.begin(), runs.end(), std::size_t{0});
  }
  return runs;
}

Specification read_specification(const Layer& root, const toml::table& t, const PreparedStudy& ps) {
  check_keys(root, t, "[[specification]]", {"name", "require", "beta", "epsilon", "sweeps"});
  TableReader get(root, t, "[[specification]]");
  Specification sp;
  sp.location = get.loc(nullptr);
  sp.name = get.file_name("name", "it names the specification's rows and files");
  get.set_context(fmt::format("specification \"{}\"", sp.name));
  sp.beta = get.num("beta", sp.beta, Range::open(0.0, 1.0));
  sp.epsilon = get.num("epsilon", sp.epsilon, Range::open(0.0, 1.0));
  const std::vector<std::size_t> runs = read_sweeps(get, sp, ps.study);
  const toml::node* req = get.node("require");
  const toml::array* a = req ? req->as_array() : nullptr;
  if (!a || a->empty() ||
      !std::all_of(a->begin(), a->end(), [](const toml::node& e) { return e.is_table(); }))
    throw ConfigError(
        fmt::format("{}: {}: require must be a non-empty array of bounds such as [{}]",
                    get.loc(req), get.context(), kExample));
  const MetricSet known(ps, runs);
  const std::string what = sp.sweeps.empty() ? "the study's runs" : "the cases of its sweeps";
  for (const auto& e : *a) {
    sp.bounds.push_back(read_bound(root, *e.as_table(), get.context() + ", require"));
    require_metric(known, sp.bounds.back().metric, root.where(e), get.context(), "require.metric",
                   what);
  }
  return sp;
}

}  // namespace

std::vector<Specification> read_specifications(const StudyFile& file, const PreparedStudy& ps) {
  std::vector<Specification> out;
  const toml::node* n = file.root().table->get("specification");
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw ConfigError(fmt::format("{}: specification must be an array of tables: [[specification]]",
                                  file.root().where(*n)));
  for (const auto& e : *a) {
    out.push_back(read_specification(file.root(), *e.as_table(), ps));
    for (std::size_t i = 0; i + 1 < out.size(); ++i)
      if (out[i].name == out.back().name)
        throw ConfigError(fmt::format(
            "{}: [[specification]]: name = \"{}\" is already used by another [[specification]]",
            out.back().location, out.back().name));
  }
  return out;
}

std::size_t read_specification_on(const TableReader& g, const PreparedStudy& ps,
                                  const SweepConfig& sc) {
  const std::string name = g.str("specification", true);
  const auto& specs = ps.study.specifications;
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw ConfigError(
        fmt::format("{}: {}: specification = \"{}\" is not a [[specification]] of the study{}; "
                    "specifications: {}",
                    g.loc(g.node("specification")), g.context(), name, did_you_mean(name, names),
                    names.empty() ? "(none)" : join(names)));
  const auto i = static_cast<std::size_t>(it - names.begin());
  const auto& sweeps = specs[i].sweeps;
  if (std::find(sweeps.begin(), sweeps.end(), sc.name) == sweeps.end())
    throw ConfigError(
        fmt::format("{}: {}: specification \"{}\" is not checked on sweep \"{}\" (its sweeps: {})",
                    g.loc(g.node("specification")), g.context(), name, sc.name, join(sweeps)));
  return i;
}

}  // namespace vsclab::loader
