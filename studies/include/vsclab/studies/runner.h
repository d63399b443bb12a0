#pragma once
/// \file runner.h
/// Runs a prepared study and writes its results into an output folder:
///   <run>.csv       signals of each run (decimated), complete when present
///   <run>.json      that run's entry of summary.json
///   summary.json    {"study", "runs": [{"name", "status", "reason", "metrics", "files", ...}]}
///   report.md       tables of metrics, convergence, exceedances, and the figures
///   figures/*.png   gnuplot figures (with their .gp scripts and data)
/// summary.json is written last, under a temporary name renamed when complete.

#include <atomic>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vsclab/studies/study.h"

namespace vsclab {

struct RunOptions {
  bool plots = true;   ///< run gnuplot on the figure scripts
  bool quiet = false;  ///< no progress lines on stdout
  /// When this becomes true (e.g. from a SIGINT handler) the current run stops, its partial
  /// files are removed, no further run starts and no summary, report or figure is written.
  const std::atomic<bool>* cancel = nullptr;
};

struct RunOutcome {
  std::string name;
  RunResult result;
  double wall_time_s = 0.0;
  bool failure_allowed = false;  ///< a case of a sweep with allow_failures
  /// Recorded (t, value) of the signals a convergence table compares with a reference run.
  std::map<std::string, std::vector<std::pair<double, double>>> series;
};

struct StudyOutcome {
  std::vector<RunOutcome> runs;
  double simulation_wall_time_s = 0.0;  ///< sum over runs, without writing figures
  bool interrupted = false;             ///< stopped by RunOptions::cancel: runs holds the complete ones
  /// True when no run failed, except cases of sweeps that allow failures.
  bool all_ok() const;
};

/// Writes `content` to "<path>.part" and renames it to `path` when complete.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// The case of a sweep with the smallest `select` metric among the runs that finished ("" if the
/// sweep selects nothing or no case finished). Ties go to the first case.
std::string best_case(const PreparedStudy& study, const StudyOutcome& outcome, const SweepConfig& sweep);

StudyOutcome run_study(const PreparedStudy& study, const std::filesystem::path& out_dir, const RunOptions& options = {});

}  // namespace vsclab
