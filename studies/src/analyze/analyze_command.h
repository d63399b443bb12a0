#pragma once
/// \file analyze_command.h
/// `vsclab analyze STUDY.toml`, private to vsclab_studies: for every run of the study whose law
/// has a describing function (or the runs its `[analysis]` table names, analysis_config.h), the
/// predicted chattering (core/analysis/predictions.h) beside the run's simulated chattering,
/// written as analysis_outputs.h describes, with the figures of analysis_figures.h. A run named
/// in `[analysis]` whose law has none, a loop that cannot be analysed at its operating point and
/// a bad `[analysis]` key are refused (ConfigError, exit 2) before anything is written.

#include <string>
#include <vector>

#include "vsclab/core/catalog.h"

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

/// Runs the command; returns 0, or 1 when a run's simulation failed (its predictions are still
/// written). Throws ConfigError for bad input and std::exception for other errors.
int analyze_command(const AnalyzeArgs& args, const Catalog& catalog);

}  // namespace vsclab
