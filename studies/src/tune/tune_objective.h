#pragma once
/// \file tune_objective.h
/// A design's value from its scenarios' results (private to vsclab_studies): each objective term
/// and constraint is a statistic over the scenarios that finished (NaN metric values left out),
/// and what the optimizer minimises adds a penalty for every unit of constraint violation and
/// every failed scenario:
///   fitness = Σ weight·statistic + penalty · (Σ max(0, constraint − max) + failures)
/// (nsga2: each term + the same penalty is one objective). A design is feasible when that sum of
/// violations is 0. The statistics are those of docs/tuning.md.

#include <cstddef>
#include <vector>

#include "certify/specification.h"
#include "tune/tune_config.h"
#include "vsclab/core/simulator.h"

namespace vsclab {

struct Evaluation {
  std::vector<double> terms;        ///< each objective term's statistic (unweighted)
  std::vector<double> constraints;  ///< each constraint's statistic
  std::size_t scenarios = 0, failures = 0;
  double violation = 0.0;       ///< Σ max(0, constraint − max) + failures
  double objective = 0.0;       ///< Σ weight·term
  std::vector<double> fitness;  ///< what the optimizer minimises (one value, or one per term)
  /// The first objective term's metric over the scenarios that finished: median, p95, worst.
  double median = 0.0, p95 = 0.0, worst = 0.0;
  /// Chattering, shown beside the objective (a design can buy a small error with a switching
  /// command): the finished scenarios with a chatter frequency (chatter_frequency_hz not null),
  /// its median over them (NaN if none), and the median and worst of command_tv_per_s.
  std::size_t chattering = 0;
  double chatter_hz_median = 0.0, command_tv_median = 0.0, command_tv_worst = 0.0;
  /// Each of TuneConfig::specifications over the scenarios (failed ones violate).
  std::vector<SpecTally> specifications;
  bool feasible() const { return violation == 0.0; }
};

/// The statistic `s` of `values` (NaN if there are none).
double scenario_statistic(std::vector<double> values, const ScenarioStatistic& s);

/// The evaluation of one design from the results of its scenarios (in scenario order).
Evaluation evaluate_scenarios(const TuneConfig& tc, const std::vector<const RunResult*>& runs);

}  // namespace vsclab
