#pragma once
/// \file tuning_outputs.h
/// The files of one tuning (private to vsclab_studies), in <out>/<tune>/: evaluations.csv (every
/// design tried), tuned.toml, rounds.csv (adversarial tuning), and the figure scripts
/// (tuning_figures.h); and <out>/tuning.md, the report of every tune (tuning_report.h).

#include <filesystem>
#include <string>
#include <vector>

#include "tune/tuning_run.h"

namespace vsclab {

/// "p95(max_abs_error)", "cvar0.9(effort_peak)": a statistic as tables name it.
std::string statistic_label(const ScenarioStatistic& s);

/// The CSV of every evaluation: evaluation, batch, the variables, the objective terms, objective,
/// the constraints, failures, violation, fitness (one per objective), feasible, best_fitness
/// (the best fitness so far; nsga2: of the first objective).
std::string evaluation_table(const TuneConfig& tune, const TuneRun& run);

/// nsga2: the front's rows (the variables and terms), the knee marked.
std::string pareto_table(const TuneConfig& tune, const TuneRun& run);

/// Adversarial tuning: a row per round — round, the round's design, its training scenarios,
/// objective and feasibility there, the worst scenario found (worst.<box key>), its robustness
/// ρ, violation (ρ < 0), the round's evaluations and simulations.
std::string rounds_table(const TuneConfig& tune, const TuneRun& run);

/// Writes evaluations.csv, tuned.toml, the figures (pareto.csv for nsga2) into `dir`; for
/// adversarial tuning (the last round's evaluations.csv) also rounds.csv, and per round
/// round<k>/evaluations.csv and round<k>/training.csv (its scenarios' values of the box's keys).
/// Returns the figures made (PNG paths relative to `dir`'s parent) when `plots`.
std::vector<std::string> write_tuning_files(const TuningStudy& study, const TuneConfig& tune,
                                            const TuneRun& run, const std::filesystem::path& dir,
                                            bool plots);

}  // namespace vsclab
