#include "falsify/falsify_problem.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/specification.h"
#include "study/case_layer.h"
#include "study/run_resolver.h"
#include "study/study_loader.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/loop_builder.h"
#include "vsclab/studies/sweep_random.h"

namespace vsclab {

FalsifyStudy load_falsify_study(const std::filesystem::path& path, const Catalog& catalog,
                                const std::vector<std::string>& overrides) {
  FalsifyStudy fs;
  fs.file = std::make_unique<loader::StudyFile>(path.string(), nullptr, overrides);
  fs.prepared = load_study_file(*fs.file, catalog);
  fs.falsifies = loader::read_falsifies(*fs.file, fs.prepared);
  return fs;
}

FalsifyProblem::FalsifyProblem(const FalsifyStudy& study, const FalsifyConfig& falsify,
                               const Catalog& catalog, DesignLayer design)
    : study_(study), fc_(falsify), catalog_(catalog), design_(std::move(design)) {
  for (std::size_t d = 0; d < dimension(); ++d)
    for (const double face : {0.0, 1.0}) {
      std::vector<double> u(dimension(), 0.5);
      u[d] = face;
      try {
        build_simulator(scenario(u, "face"), catalog);
      } catch (const ConfigError& e) {
        const std::vector<double> v = values(u);
        std::string at;
        for (std::size_t k = 0; k < v.size(); ++k)
          at += fmt::format("{}{} = {}", k ? ", " : "", fc_.keys[k].param.key, value_text(k, v[k]));
        throw ConfigError(fmt::format(
            "{}: falsify \"{}\": the box of sweep \"{}\" reaches values the base run \"{}\" "
            "does not accept ({}: the {} face of `{}`): {}",
            fc_.location, fc_.name, fc_.sweep, fc_.base, at, face ? "upper" : "lower",
            fc_.dimensions[d], e.what()));
      }
    }
}

std::vector<double> FalsifyProblem::values(const std::vector<double>& unit) const {
  std::vector<double> out;
  for (const FalsifyKey& k : fc_.keys) {
    // u = 1 is outside draw_random's [0, 1): the largest double below 1 keeps integers in range.
    const double u = std::clamp(unit.at(k.dimension), 0.0, std::nextafter(1.0, 0.0));
    out.push_back(random_value(k.param, u, 0.5));
  }
  return out;
}

std::string FalsifyProblem::value_text(std::size_t key, double value) const {
  if (fc_.keys.at(key).param.dist == "integers")
    return fmt::format("{}", static_cast<std::int64_t>(value));
  return fmt::format("{}", value);
}

loader::CaseLayer FalsifyProblem::layer(const std::vector<double>& v) const {
  loader::CaseLayer layer(fc_.location, fmt::format("falsify \"{}\"", fc_.name),
                          "the sweep's random keys", "the scenario");
  for (std::size_t k = 0; k < fc_.keys.size(); ++k) {
    if (fc_.keys[k].param.dist == "integers")
      layer.set(fc_.keys[k].param.key, toml::value<std::int64_t>(static_cast<std::int64_t>(v[k])));
    else
      layer.set(fc_.keys[k].param.key, toml::value<double>(v[k]));
  }
  return layer;
}

RunConfig FalsifyProblem::scenario(const std::vector<double>& unit, const std::string& name) const {
  loader::CaseLayer layer = this->layer(values(unit));
  if (design_) design_(layer);
  const RunConfig& base = study_.prepared.study.runs.at(fc_.base_run);
  const bool filters = layer.sets_filters();
  toml::table chain = filters ? layer.filter_chain(base) : toml::table{};
  toml::table table = layer.take();
  if (filters) table.insert("filters", std::move(*chain["filters"].as_array()));
  const loader::Layer scenario_layer{
      &table, fmt::format("{} (falsify \"{}\", scenario {})", fc_.location, fc_.name, name), false,
      ""};
  RunConfig rc = loader::resolve_run(study_.file->run_source(base.name, &scenario_layer), catalog_);
  rc.name = name;
  rc.write_signals = false;
  return rc;
}

PreparedStudy FalsifyProblem::cases(const std::vector<std::vector<double>>& points,
                                    const std::string& label) const {
  PreparedStudy ps;
  ps.study.name = study_.prepared.study.name + "/" + label;
  ps.study.seed = study_.prepared.study.seed;
  ps.study.source = study_.prepared.study.source;
  for (std::size_t i = 0; i < points.size(); ++i) {
    RunConfig rc = scenario(points[i], fmt::format("{}_{:03}", label, i));
    ps.simulators.push_back(build_simulator(rc, catalog_));
    ps.study.runs.push_back(std::move(rc));
  }
  return ps;
}

double FalsifyProblem::badness(const RunResult& run) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!run.ok) return kInf;
  if (fc_.specification >= 0)
    return -spec_robustness(
        study_.prepared.study.specifications.at(static_cast<std::size_t>(fc_.specification)), run);
  const double v = run.metrics.value(fc_.metric);
  return std::isnan(v) ? kInf : v;
}

}  // namespace vsclab
