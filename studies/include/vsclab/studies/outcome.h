#pragma once
/// \file outcome.h
/// What a study's runs gave: one RunOutcome per run, in study order, and the StudyOutcome of
/// the whole study. The runner (runner.h) produces them; the report, the figures and the sweep
/// tables read them.

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "vsclab/studies/study.h"

namespace vsclab {

/// The result of one run of a study.
struct RunOutcome {
  std::string name;
  RunResult result;
  double wall_time_s = 0.0;
  bool failure_allowed = false;  ///< a case of a sweep with allow_failures
  /// Recorded (t, value) of the signals a convergence table compares with a reference run or a
  /// time figure low-passes (`lowpass`).
  std::map<std::string, std::vector<std::pair<double, double>>> series;
};

/// The result of a whole study on this process.
struct StudyOutcome {
  std::vector<RunOutcome> runs;
  double simulation_wall_time_s = 0.0;  ///< sum over the runs computed here, without figures
  double wall_time_s = 0.0;             ///< elapsed time of run_study on this process
  bool interrupted = false;    ///< stopped by RunOptions::cancel: runs holds the complete ones
  std::size_t total_runs = 0;  ///< runs of the study
  std::size_t resumed = 0;     ///< runs taken from the journal of an interrupted run
  std::size_t computed = 0;    ///< runs simulated by this process
  std::size_t in_lanes = 0;    ///< of those, the runs stepped in ensembles (SIMD lanes)
  bool writer = true;          ///< this process wrote the files (rank 0); others have runs empty
  /// True when no run failed, except cases of sweeps that allow failures.
  bool all_ok() const;
};

/// The case of a sweep with the smallest `select` metric among the runs that finished ("" if the
/// sweep selects nothing or no case finished). Ties go to the first case.
std::string best_case(const PreparedStudy& study, const StudyOutcome& outcome,
                      const SweepConfig& sweep);

}  // namespace vsclab
