#include "tune/tuning_problem.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "falsify/falsify_problem.h"
#include "study/run_key.h"
#include "study/run_resolver.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/loop_builder.h"

namespace vsclab {

TuningProblem::TuningProblem(const TuningStudy& study, const TuneConfig& tune,
                             const Catalog& catalog)
    : study_(study), tune_(tune), catalog_(catalog), start_unit_(unit(start())) {
  const std::size_t scenario = tune.training_runs.at(0);
  for (std::size_t k = 0; k < tune.variables.size(); ++k) {
    const DesignVariable& v = tune.variables[k];
    for (const double bound : {v.min, v.max}) {
      std::vector<double> design = start();
      design[k] = v.integer ? std::round(bound) : bound;
      try {
        build_simulator(design_case(design, scenario), catalog);
      } catch (const ConfigError& e) {
        throw ConfigError(
            fmt::format("{}: tune \"{}\", variable \"{}\": the bound {} is not a "
                        "value the run accepts: {}",
                        v.location, tune.name, v.key, bound, e.what()));
      }
    }
  }
}

std::vector<double> TuningProblem::values(const std::vector<double>& unit) const {
  std::vector<double> out;
  for (std::size_t k = 0; k < tune_.variables.size(); ++k) {
    const DesignVariable& v = tune_.variables[k];
    if (unit.at(k) == start_unit_.at(k)) {
      out.push_back(v.start);
      continue;
    }
    const double u = std::clamp(unit.at(k), 0.0, 1.0);
    double x = v.log ? std::exp(std::log(v.min) + u * (std::log(v.max) - std::log(v.min)))
                     : v.min + u * (v.max - v.min);
    // The cube's faces are the bounds themselves (exp(log(max)) may miss max by an ulp).
    if (u == 0.0) x = v.min;
    if (u == 1.0) x = v.max;
    if (v.integer) x = std::clamp(std::round(x), std::ceil(v.min), std::floor(v.max));
    out.push_back(std::clamp(x, v.min, v.max));
  }
  return out;
}

std::vector<double> TuningProblem::unit(const std::vector<double>& values) const {
  std::vector<double> out;
  for (std::size_t k = 0; k < tune_.variables.size(); ++k) {
    const DesignVariable& v = tune_.variables[k];
    const double x = std::clamp(values.at(k), v.min, v.max);
    out.push_back(v.log ? (std::log(x) - std::log(v.min)) / (std::log(v.max) - std::log(v.min))
                        : (x - v.min) / (v.max - v.min));
  }
  return out;
}

std::vector<double> TuningProblem::start() const {
  std::vector<double> out;
  for (const auto& v : tune_.variables) out.push_back(v.start);
  return out;
}

void set_design(loader::CaseLayer& layer, const TuneConfig& tune,
                const std::vector<double>& design) {
  for (std::size_t k = 0; k < tune.variables.size(); ++k) {
    const DesignVariable& v = tune.variables[k];
    if (v.integer_param)
      layer.set(v.key, toml::value<std::int64_t>(static_cast<std::int64_t>(design[k])));
    else
      layer.set(v.key, toml::value<double>(design[k]));
  }
}

std::size_t TuningProblem::add_scenario(std::shared_ptr<const FalsifyProblem> box,
                                        std::vector<double> values) {
  added_.push_back({std::move(box), std::move(values)});
  return study_.prepared.study.runs.size() + added_.size() - 1;
}

RunConfig TuningProblem::design_case(const std::vector<double>& design, std::size_t run) const {
  const std::size_t n = study_.prepared.study.runs.size();
  const AddedScenario* added = run >= n ? &added_.at(run - n) : nullptr;
  const RunConfig& scenario =
      study_.prepared.study.runs.at(added ? added->box->config().base_run : run);
  // An added scenario: its keys and the design's in one layer above the base run, as the
  // falsification that found it ran the design there.
  loader::CaseLayer layer =
      added ? added->box->layer(added->values)
            : loader::CaseLayer(tune_.location, fmt::format("tune \"{}\"", tune_.name),
                                "design variables", "the design");
  set_design(layer, tune_, design);
  // A filterN variable: the scenario's filter chain (as it resolved) with the design's values,
  // whole, since a layer's `filters` list replaces the lower ones.
  const bool filters = layer.sets_filters();
  toml::table chain = filters ? layer.filter_chain(scenario) : toml::table{};
  toml::table table = layer.take();
  if (filters) table.insert("filters", std::move(*chain["filters"].as_array()));
  const loader::Layer design_layer{
      &table,
      fmt::format("{} (tune \"{}\", design {}{})", tune_.location, tune_.name,
                  fmt::join(design, ", "), added ? ", an added scenario" : ""),
      false, ""};
  return loader::resolve_run(study_.file->run_source(scenario.name, &design_layer), catalog_);
}

PreparedStudy TuningProblem::cases(const std::vector<std::vector<double>>& designs,
                                   const std::vector<std::size_t>& scenarios,
                                   const std::string& label) const {
  PreparedStudy ps;
  ps.study.name = study_.prepared.study.name + "/" + label;
  ps.study.seed = study_.prepared.study.seed;
  ps.study.source = study_.prepared.study.source;
  for (std::size_t d = 0; d < designs.size(); ++d)
    for (std::size_t s = 0; s < scenarios.size(); ++s) {
      RunConfig rc = design_case(designs[d], scenarios[s]);
      rc.name = fmt::format("{}_{:03}_{:03}", label, d, s);
      rc.write_signals = false;
      ps.simulators.push_back(build_simulator(rc, catalog_));
      ps.study.runs.push_back(std::move(rc));
    }
  return ps;
}

std::vector<double> TuningProblem::scenario_values(std::size_t run,
                                                   const std::vector<std::string>& keys) const {
  const RunConfig rc = design_case(start(), run);
  std::vector<double> out;
  for (const auto& key : keys) {
    const ParamValue* v = loader::effective_value(rc, key);
    out.push_back(v && std::holds_alternative<double>(*v) ? std::get<double>(*v)
                  : v && std::holds_alternative<std::int64_t>(*v)
                      ? static_cast<double>(std::get<std::int64_t>(*v))
                      : std::nan(""));
  }
  return out;
}

std::string TuningProblem::scenario_name(std::size_t run) const {
  const std::size_t n = study_.prepared.study.runs.size();
  return run < n ? study_.prepared.study.runs[run].name : fmt::format("added_{}", run - n + 1);
}

Evaluation TuningProblem::evaluate(const std::vector<CaseRecord>& records, std::size_t d,
                                   std::size_t n) const {
  std::vector<const RunResult*> runs;
  for (std::size_t s = 0; s < n; ++s) runs.push_back(&records.at(d * n + s).result);
  return evaluate_scenarios(tune_, runs);
}

}  // namespace vsclab
