#pragma once
/// \file tuning.h
/// `vsclab tune`: robust design of a study's gains over uncertain scenarios. Each [[tune]]
/// section (docs/tuning.md) names design variables (run keys with bounds), a training sweep (its
/// cases are the scenarios), an optional validation sweep (the same definition, another seed),
/// an objective and constraints (statistics over the scenarios of metrics) and an optimizer
/// (pagmo2's cmaes, de, pso or nsga2, or random search) with a budget of evaluations. Every
/// design's scenarios run as cases through the execution layer (its thread pool and journal),
/// a batch of designs at a time, so the evaluations — and the designs proposed — do not depend
/// on the thread count; an interrupted tuning run again into the same folder resumes from the
/// journals of its batches. Outputs, per tune, in <out>/<tune>/:
///   evaluations.csv   every design tried: variables, objective terms, constraints, penalty
///   tuned.toml        the study with the tuned design in its base runs (`vsclab run` accepts it
///                     and reproduces the reported objective exactly)
///   convergence.gp    best fitness against evaluations (and .png with gnuplot); nsga2:
///   pareto.csv, pareto.gp   the non-dominated designs, the knee point marked
/// and <out>/tuning.md, the report: per tune the design, training and validation side by side.

#include <filesystem>
#include <string>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/studies/outcome.h"
#include "vsclab/studies/run_options.h"

namespace vsclab {

/// What one [[tune]] gave.
struct TuneResult {
  std::string name;
  std::size_t evaluations = 0;
  std::vector<std::string> keys;      ///< the design variables
  std::vector<double> best;           ///< the best design (nsga2: the knee point)
  double best_fitness = 0.0;          ///< what the optimizer minimised, at the best design
  double objective = 0.0;             ///< the weighted objective at the best design (training)
  bool feasible = false;              ///< the best design satisfies every constraint
  double validation_objective = 0.0;  ///< the same on the validation set (NaN without one)
  std::filesystem::path tuned_file;   ///< <out>/<tune>/tuned.toml
};

struct TuningOutcome {
  std::vector<TuneResult> tunes;
  bool interrupted = false;  ///< RunOptions::cancel stopped it: run again to resume
  double wall_time_s = 0.0;
};

/// Runs every [[tune]] of `study` (with `vsclab run --set` overrides) into `out`. Throws
/// ConfigError for a bad study or [[tune]] (file:line:col), std::exception for other errors.
TuningOutcome tune_study(const std::filesystem::path& study, const Catalog& catalog,
                         const std::vector<std::string>& overrides,
                         const std::filesystem::path& out, const RunOptions& options);

/// The weighted objective of tune `tune` of `study` on the training cases of a completed run of
/// that study (`vsclab run`'s outcome): how a test checks that tuned.toml reproduces the
/// reported objective.
double tuning_objective(const std::filesystem::path& study, const Catalog& catalog,
                        const std::string& tune, const StudyOutcome& outcome);

}  // namespace vsclab
