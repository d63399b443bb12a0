#pragma once
/// \file tuning_run.h
/// One tuning as it ran (private to vsclab_studies): every design tried with its evaluation,
/// the best one (nsga2: the front and its knee), and the validation of the start and the best.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "tune/tune_objective.h"
#include "tune/tuning_problem.h"
#include "vsclab/studies/progress.h"
#include "vsclab/studies/run_options.h"

namespace vsclab {

struct Catalog;
struct FalsifyStudy;

struct EvaluationRow {
  std::size_t batch = 0;
  std::vector<double> values;  ///< the variables' values
  Evaluation eval;
};

/// One round of adversarial tuning (tune_config.h AdversarialConfig).
struct AdversarialRound {
  std::vector<EvaluationRow> rows;  ///< the round's tuning, in the order evaluated
  std::size_t best = 0;             ///< its best row: the round's design
  /// The training scenarios, each as the values of the box's keys in its cases (the study's
  /// sweep cases, then the scenarios added by the rounds before).
  std::vector<std::string> training_names;
  std::vector<std::vector<double>> training_values;
  std::vector<double> worst;  ///< the worst scenario the falsification found: the box's values
  double robustness = 0.0;    ///< its robustness ρ (< 0: the specification is violated)
  std::size_t falsified = 0;  ///< the scenarios the falsification ran
  bool violation() const { return robustness < 0.0 || std::isnan(robustness); }
  /// The round's simulations: its evaluations times its training scenarios, and the falsified.
  std::size_t simulations() const { return rows.size() * training_values.size() + falsified; }
};

struct TuneRun {
  std::vector<EvaluationRow> rows;  ///< in the order evaluated; row 0 is the starting design
  std::size_t best = 0;             ///< the best row (nsga2: the knee of the front)
  std::vector<std::size_t> front;   ///< nsga2: the non-dominated feasible rows (else empty)
  std::optional<Evaluation> validation_start, validation_best;
  std::vector<Evaluation> validation_compare;  ///< TuneConfig::compare's designs
  /// Adversarial tuning: its rounds (rows and best are the last round's) and the box's keys.
  std::vector<AdversarialRound> rounds;
  std::vector<std::string> box_keys;
  bool interrupted = false;
  double wall_time_s = 0.0;
};

/// The designs evaluated: every round's for adversarial tuning.
std::size_t evaluations_of(const TuneRun& run);

/// Runs the batch `ps` (cases of a tuning) in `dir` on the execution layer: the runs its
/// journal records with the same fingerprint are not simulated again. The records in run order;
/// nothing if RunOptions::cancel stopped it.
std::optional<std::vector<CaseRecord>> run_batch(const PreparedStudy& ps,
                                                 const std::filesystem::path& dir,
                                                 const RunOptions& options);

/// Tunes `problem`: batches of the optimizer until the budget, then the validation. An
/// adversarial tune (TuneConfig::adversarial) runs its rounds (adversarial.cpp) on `falsify`,
/// the study loaded for falsification, adding scenarios to `problem`.
TuneRun run_tuning(TuningProblem& problem, const FalsifyStudy* falsify, const Catalog& catalog,
                   const std::filesystem::path& dir, const RunOptions& options);

/// Thrown by search_designs and validate_designs when RunOptions::cancel stopped a batch.
struct SearchInterrupted {};

/// The progress of a tuning: its line, and what on_tune_batch is told.
struct TuningProgress {
  Progress& line;
  std::size_t done = 0;   ///< the evaluations of earlier rounds
  std::size_t total = 0;  ///< the evaluations planned
};

/// The optimizer's batches from `start` (the variables' values) on `scenarios` into
/// `dir`/batches, until the budget: the rows in `rows`.
void search_designs(const TuningProblem& problem, const std::vector<std::size_t>& scenarios,
                    const std::vector<double>& start, const std::filesystem::path& dir,
                    const RunOptions& options, TuningProgress& progress,
                    std::vector<EvaluationRow>& rows);

/// The validation of the start, the best and the compared designs (into `dir`/validation).
void validate_designs(const TuningProblem& problem, const std::filesystem::path& dir,
                      const RunOptions& options, TuneRun& run);

/// Adversarial tuning's rounds (tune_config.h AdversarialConfig) into `dir`/round<k>: `run`'s
/// rounds, and its rows and best are the last round's.
void run_adversarial(TuningProblem& problem, const FalsifyStudy& falsify, const Catalog& catalog,
                     const std::filesystem::path& dir, const RunOptions& options,
                     TuningProgress& progress, TuneRun& run);

/// The best row: the least fitness, a feasible row before any infeasible one (ties: the first).
std::size_t best_row(const std::vector<EvaluationRow>& rows);
/// nsga2: the feasible rows no other feasible row dominates (by terms), and their knee — the
/// one closest to the ideal point once each term is scaled to [0, 1] over the front.
std::vector<std::size_t> pareto_front(const std::vector<EvaluationRow>& rows);
std::size_t knee_point(const std::vector<EvaluationRow>& rows,
                       const std::vector<std::size_t>& front);

}  // namespace vsclab
