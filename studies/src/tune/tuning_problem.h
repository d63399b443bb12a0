#pragma once
/// \file tuning_problem.h
/// A tuning problem (private to vsclab_studies): a design — a point of the unit cube, mapped to
/// the variables' bounds on their scales and rounded where integer — becomes one run per
/// scenario of a sweep (the sweep's case with the design's layer just above its own), and the
/// results of those runs become the design's Evaluation (tune_objective.h). An evaluation is a
/// function of the design, the scenario set and the study seed only.

#include <memory>
#include <string>
#include <vector>

#include "study/case_layer.h"
#include "tune/tune_config.h"
#include "tune/tune_objective.h"
#include "tune/tuning_study.h"
#include "vsclab/studies/case_record.h"

namespace vsclab {

class FalsifyProblem;

class TuningProblem {
 public:
  /// Checks that each variable's bounds are values its parameter accepts (the other variables
  /// at the start): a ConfigError at the variable otherwise.
  TuningProblem(const TuningStudy& study, const TuneConfig& tune, const Catalog& catalog);

  const TuneConfig& tune() const { return tune_; }
  /// The variables' values of a point of the unit cube (clamped to it); the starting design's
  /// point gives the starting values exactly (a log scale's round trip would not).
  std::vector<double> values(const std::vector<double>& unit) const;
  /// The point of the unit cube of the variables' values (the inverse of values()).
  std::vector<double> unit(const std::vector<double>& values) const;
  /// The variables' values of the base runs (clamped to the bounds): the starting design.
  std::vector<double> start() const;

  /// Adds a scenario that is no run of the study: the base run of `box` (a falsification's box,
  /// kept here; its study must outlive this) with the box's keys at `values` — a worst
  /// scenario of adversarial tuning. Its index for cases() comes after the study's runs.
  std::size_t add_scenario(std::shared_ptr<const FalsifyProblem> box, std::vector<double> values);

  /// The runs of `designs` (variables' values) on the S scenarios `scenarios` (indices of
  /// sweep cases in Study::runs, or of add_scenario()): run d·S + s is design d on scenario s,
  /// named <label>_<d>_<s>, writing no signals.
  PreparedStudy cases(const std::vector<std::vector<double>>& designs,
                      const std::vector<std::size_t>& scenarios, const std::string& label) const;
  /// The values at `keys` (real or integer run keys) of scenario `run`'s case, as it resolves
  /// (with the starting design); NaN for a key it has no number at.
  std::vector<double> scenario_values(std::size_t run, const std::vector<std::string>& keys) const;
  /// The name of scenario `run`: its sweep case's, or "added_<k>" (k from 1) for add_scenario's.
  std::string scenario_name(std::size_t run) const;
  /// The evaluation of design d of a batch of cases() on S scenarios, from its records.
  Evaluation evaluate(const std::vector<CaseRecord>& records, std::size_t d,
                      std::size_t scenarios) const;

 private:
  RunConfig design_case(const std::vector<double>& design, std::size_t run) const;

  struct AddedScenario {
    std::shared_ptr<const FalsifyProblem> box;
    std::vector<double> values;
  };

  const TuningStudy& study_;
  const TuneConfig& tune_;
  const Catalog& catalog_;
  std::vector<double> start_unit_;
  std::vector<AddedScenario> added_;
};

/// Sets the design's values at the variables' keys of `layer` (an integer parameter as an
/// integer): what a design's case layer and the tuned study file's base runs receive.
void set_design(loader::CaseLayer& layer, const TuneConfig& tune,
                const std::vector<double>& design);

}  // namespace vsclab
