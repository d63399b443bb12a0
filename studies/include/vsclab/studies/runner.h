#pragma once
/// \file runner.h
/// Runs a prepared study and writes its results into an output folder:
///   <run>.csv            signals of each run (decimated), complete when present
///   <run>.json           that run's entry of summary.json
///   sweep_<name>.csv     one row per case of each sweep: its values and every metric
///   sweep_<name>.json    the same, with statistics per base run (sweep_table.h)
///   journal/runs-<r>.jsonl  every finished run's record, appended as it finishes (journal.h)
///   summary.json         {"study", "runs": [{"name", "status", "reason", "metrics", ...}], ...}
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
///
/// The steps, each in its own file: plan the runs (run_plan), prepare the folder and resume
/// from the journal (resume), share the runs among processes (process_share), execute them on
/// the thread pool (run_execution), gather the records on rank 0 (process_share) and write the
/// outputs (study_outputs, summary_json).

#include <filesystem>

#include "vsclab/studies/outcome.h"
#include "vsclab/studies/run_options.h"
#include "vsclab/studies/study.h"

namespace vsclab {

/// Runs every run of `study` not already recorded in the journal of `out_dir`, then (on rank 0,
/// unless interrupted) writes the files above. Throws on an I/O error or a failure of the
/// framework; a run that fails is a result (RunResult::ok false), not an exception.
StudyOutcome run_study(const PreparedStudy& study, const std::filesystem::path& out_dir,
                       const RunOptions& options = {});

}  // namespace vsclab
