#pragma once
/// \file runner.h
/// Runs a prepared study and writes its results into an output folder:
///   <run>.csv            signals of each run (decimated), complete when present
///   <run>.json           that run's entry of summary.json
///   sweep_<name>.csv     one row per case of each sweep: its values and every metric
///   sweep_<name>.json    the same, with statistics per base run (sweep_table.h)
///   journal/runs-<r>.jsonl  every finished run's record, appended as it finishes (journal.h)
///   summary.json         {"study", "runs": [{"name", "status", "reason", "metrics", "files", ...}]}
///   report.md            tables of metrics, convergence, sweeps, exceedances, and the figures
///   figures/*.png        gnuplot figures (with their .gp scripts and data)
/// summary.json is written last, under a temporary name renamed when complete.
///
/// Runs execute on a pool of threads, and may be spread over processes (transport.h). Every
/// result goes through its CaseRecord before it is written, and files are written in study
/// order, so the output is the same bytes whatever the thread and process counts. A study
/// interrupted (RunOptions::cancel) leaves its journal; run again into the same folder it
/// skips the runs recorded there with an unchanged configuration, and completes the same files
/// as an uninterrupted run. A folder whose summary.json exists holds a complete study: running
/// into it again starts afresh.

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "vsclab/studies/study.h"

namespace vsclab {

class CaseTransport;

struct RunOptions {
  bool plots = true;   ///< run gnuplot on the figure scripts
  bool quiet = false;  ///< no per-run lines on stdout
  bool progress = false;  ///< a live progress line on stderr (the CLI: stderr is a terminal, no --quiet)
  int threads = 1;     ///< worker threads; 0: one per hardware thread
  bool fresh = false;  ///< ignore a journal left by an interrupted run of the study in the folder
  CaseTransport* transport = nullptr;  ///< processes to share the runs with (nullptr: this one only)
  /// Called (from a worker thread, serialised) after each run this process completes, with the
  /// number completed so far. For tests and front ends.
  std::function<void(std::size_t)> on_run_done = nullptr;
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
  double simulation_wall_time_s = 0.0;  ///< sum over the runs computed here, without writing figures
  double wall_time_s = 0.0;             ///< elapsed time of run_study on this process
  bool interrupted = false;             ///< stopped by RunOptions::cancel: runs holds the complete ones
  std::size_t total_runs = 0;           ///< runs of the study
  std::size_t resumed = 0;              ///< runs taken from the journal of an interrupted run
  std::size_t computed = 0;             ///< runs simulated by this process
  bool writer = true;                   ///< this process wrote the files (rank 0); others have runs empty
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
