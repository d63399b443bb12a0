#pragma once
/// \file tuning_run.h
/// One tuning as it ran (private to vsclab_studies): every design tried with its evaluation,
/// the best one (nsga2: the front and its knee), and the validation of the start and the best.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "tune/tune_objective.h"
#include "tune/tuning_problem.h"
#include "vsclab/studies/run_options.h"

namespace vsclab {

struct EvaluationRow {
  std::size_t batch = 0;
  std::vector<double> values;  ///< the variables' values
  Evaluation eval;
};

struct TuneRun {
  std::vector<EvaluationRow> rows;  ///< in the order evaluated; row 0 is the starting design
  std::size_t best = 0;             ///< the best row (nsga2: the knee of the front)
  std::vector<std::size_t> front;   ///< nsga2: the non-dominated feasible rows (else empty)
  std::optional<Evaluation> validation_start, validation_best;
  std::vector<Evaluation> validation_compare;  ///< TuneConfig::compare's designs
  bool interrupted = false;
  double wall_time_s = 0.0;
};

/// Runs the batch `ps` (cases of a tuning) in `dir` on the execution layer: the runs its
/// journal records with the same fingerprint are not simulated again. The records in run order;
/// nothing if RunOptions::cancel stopped it.
std::optional<std::vector<CaseRecord>> run_batch(const PreparedStudy& ps,
                                                 const std::filesystem::path& dir,
                                                 const RunOptions& options);

/// Tunes `problem`: batches of the optimizer until the budget, then the validation.
TuneRun run_tuning(const TuningProblem& problem, const std::filesystem::path& dir,
                   const RunOptions& options);

/// The best row: the least fitness, a feasible row before any infeasible one (ties: the first).
std::size_t best_row(const std::vector<EvaluationRow>& rows);
/// nsga2: the feasible rows no other feasible row dominates (by terms), and their knee — the
/// one closest to the ideal point once each term is scaled to [0, 1] over the front.
std::vector<std::size_t> pareto_front(const std::vector<EvaluationRow>& rows);
std::size_t knee_point(const std::vector<EvaluationRow>& rows,
                       const std::vector<std::size_t>& front);

}  // namespace vsclab
