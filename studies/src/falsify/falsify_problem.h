#pragma once
/// \file falsify_problem.h
/// A worst-case search problem (private to vsclab_studies): a point of the unit cube of a
/// sweep's random groups is a scenario — each random key at the value its distribution gives
/// at that uniform (random_value in sweep_random.h), so the box is the distribution's support and
/// keys of one group move together — and becomes one run of the design under test (the base
/// run with the scenario's layer just above its own, as a sweep case). The scenario's badness is
/// the metric maximised, or the specification's violation −ρ; a failed run or NaN is +∞.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "falsify/falsify_config.h"
#include "study/case_layer.h"
#include "study/study_file.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/simulator.h"

namespace vsclab {

/// A study loaded for falsification: the open file (which resolves a scenario's run with the
/// same layers as `vsclab run`), the prepared study and its [[falsify]] sections.
struct FalsifyStudy {
  std::unique_ptr<loader::StudyFile> file;
  PreparedStudy prepared;
  std::vector<FalsifyConfig> falsifies;
};

/// Loads and validates `path` (with `vsclab run --set` overrides) and its [[falsify]] sections.
FalsifyStudy load_falsify_study(const std::filesystem::path& path, const Catalog& catalog,
                                const std::vector<std::string>& overrides);

class FalsifyProblem {
 public:
  /// Sets a design's keys in a scenario's layer (adversarial tuning: the design under test is a
  /// tune's current design in the base run).
  using DesignLayer = std::function<void(loader::CaseLayer&)>;

  /// Checks that the box's faces are values the base run accepts: a ConfigError otherwise.
  /// `design`, if given, adds its keys to every scenario's layer.
  FalsifyProblem(const FalsifyStudy& study, const FalsifyConfig& falsify, const Catalog& catalog,
                 DesignLayer design = nullptr);

  const FalsifyConfig& config() const { return fc_; }
  std::size_t dimension() const { return fc_.dimensions.size(); }
  /// The value of each key of the box at a point of the unit cube (clamped to it).
  std::vector<double> values(const std::vector<double>& unit) const;
  /// The layer that sets each key of the box to its value in `values` (an integer for
  /// `integers`): a scenario's case layer, and what worst.toml writes into the base run.
  loader::CaseLayer layer(const std::vector<double>& values) const;
  /// The scenario's run of the design under test, named `name`, writing no signals.
  RunConfig scenario(const std::vector<double>& unit, const std::string& name) const;
  /// The runs of `points`, named <label>_<i>.
  PreparedStudy cases(const std::vector<std::vector<double>>& points,
                      const std::string& label) const;
  /// The metric, or the specification's violation −ρ; +∞ for a failed run or a NaN value.
  double badness(const RunResult& run) const;
  /// The key's value as the study file writes it (an integer for `integers`).
  std::string value_text(std::size_t key, double value) const;

 private:
  const FalsifyStudy& study_;
  const FalsifyConfig& fc_;
  const Catalog& catalog_;
  DesignLayer design_;
};

}  // namespace vsclab
