#pragma once
/// \file resume.h
/// Resuming a study that was interrupted (private to vsclab_studies). An interrupted run leaves
/// its journal and no summary.json in the output folder; run again into that folder, the study
/// takes from the journal every run recorded with an unchanged configuration (the same
/// fingerprint) and whose files are there, and simulates the rest.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

#include "execution/run_plan.h"
#include "vsclab/studies/case_record.h"
#include "vsclab/studies/transport.h"

namespace vsclab {

/// Makes `out` ready for a run of `study` on every process of `transport` and says whether the
/// study starts afresh: when `fresh` is asked, or any process finds a summary.json (a complete
/// study) or no journal. Every process decides before rank 0 changes the folder: it removes
/// the old summary and report (they must not pass for this run's) and, starting afresh, the
/// journal. Returns when every process is done (a barrier).
bool prepare_folder(const Study& study, const std::filesystem::path& out, bool fresh,
                    CaseTransport& transport);

/// Puts into `records` (one slot per run) every record of the journal in `out` that matches
/// `plan`, and whose <run>.csv and <run>.json exist if the run writes signals. Returns how many.
std::size_t resume_from_journal(const Study& study, const RunPlan& plan,
                                const std::filesystem::path& out,
                                std::vector<std::optional<CaseRecord>>& records);

}  // namespace vsclab
