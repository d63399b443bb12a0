#pragma once
/// \file run_execution.h
/// Executing this process's share of a study's runs on a pool of threads (private to
/// vsclab_studies). Each run writes its CSV as it goes; when it finishes, its record goes
/// through its text form (case_record.h) and is appended to the journal, then its <run>.json
/// is written from the record as read back — like a resumed or gathered run — and a line is
/// printed (unless quiet).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "execution/run_plan.h"
#include "vsclab/studies/case_record.h"
#include "vsclab/studies/run_options.h"
#include "vsclab/studies/transport.h"

namespace vsclab {

struct Execution {
  std::size_t completed = 0;            ///< runs this process completed
  std::size_t in_lanes = 0;             ///< of those, the runs stepped in ensembles
  bool interrupted = false;             ///< RunOptions::cancel stopped it
  double simulation_wall_time_s = 0.0;  ///< sum of the wall times of the runs completed
  std::string record_lines;             ///< the records of the runs completed, in study order
};

/// Runs `mine` (indices into the study's runs) on RunOptions::threads threads and puts each
/// completed run's record into `records`. `resumed` runs were taken from the journal (they
/// count as done in the progress line of a single process). Rethrows the first exception of a
/// worker once every worker has stopped.
Execution execute_runs(const PreparedStudy& study, const RunPlan& plan,
                       const std::vector<std::size_t>& mine, const std::filesystem::path& out,
                       const RunOptions& options, const CaseTransport& transport,
                       std::size_t resumed, std::vector<std::optional<CaseRecord>>& records);

}  // namespace vsclab
