#pragma once
/// \file analyze_command.h
/// `vsclab analyze STUDY.toml`, private to vsclab_studies: for every run of the study whose law
/// has a describing function (or the runs its `[analysis]` table names, analysis_config.h), the
/// predicted chattering (core/analysis/predictions.h) beside the run's simulated chattering,
/// written as analysis_outputs.h describes, with the figures of analysis_figures.h. A run named
/// in `[analysis]` whose law has none, a loop that cannot be analysed at its operating point and
/// a bad `[analysis]` key are refused (ConfigError, exit 2) before anything is written.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "analyze/analysis_config.h"
#include "analyze/run_analysis.h"
#include "vsclab/core/catalog.h"
#include "vsclab/studies/study_config.h"

namespace vsclab {

/// The options of `analyze` as given on the command line.
struct AnalyzeArgs {
  std::string study_file;
  std::string out_dir;            ///< "": results/<study name>/analysis
  std::vector<std::string> sets;  ///< --set KEY=VALUE, in order (as `run`)
  bool quiet = false;
  bool no_plots = false;  ///< --no-plots: figure scripts and data, no gnuplot
  int threads = -1;       ///< -j; <= 0: one per hardware thread
};

/// A study analysed: the study as loaded, its [analysis] table, and every run analysed or
/// skipped (with the reason), in study order.
struct StudyAnalysis {
  PreparedStudy study;
  AnalysisConfig config;
  std::vector<RunAnalysis> runs;
  std::size_t skipped = 0;  ///< runs without predictions (a law without a describing function)
};

/// Called once the runs to analyse are chosen, before they are analysed: the study, how many
/// runs will be analysed and how many are skipped (`vsclab analyze` prints its first line).
using SelectedRuns =
    std::function<void(const PreparedStudy& study, std::size_t analysed, std::size_t skipped)>;

/// The command's work without its files: loads the study with its --set overrides (those of
/// [analysis] apart), reads [analysis], and analyses and simulates the runs it selects on
/// `args.threads` threads. Throws ConfigError for bad input (nothing is written).
StudyAnalysis analyse_study(const AnalyzeArgs& args, const Catalog& catalog,
                            const SelectedRuns& on_selected = nullptr);

/// Writes the files of analysis_outputs.h and the figures of analysis_figures.h into `out`
/// (gnuplot run when `plots`); returns the PNGs' names.
std::vector<std::string> write_study_analysis(const StudyAnalysis& analysis,
                                              const std::filesystem::path& out, bool plots);

/// Runs the command; returns 0, or 1 when a run's simulation failed (its predictions are still
/// written). Throws ConfigError for bad input and std::exception for other errors.
int analyze_command(const AnalyzeArgs& args, const Catalog& catalog);

}  // namespace vsclab
