#pragma once
/// \file process_share.h
/// How the runs of a study are shared among the processes of a CaseTransport (private to
/// vsclab_studies): process `rank` of `size` takes every size-th run still to do, round robin
/// over the runs in study order, and rank 0 receives every other process's records.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vsclab/studies/case_record.h"
#include "vsclab/studies/transport.h"

namespace vsclab {

/// The indices of the runs this process does: those without a record (not resumed), every
/// size-th of them from its rank.
std::vector<std::size_t> share_of(const std::vector<std::optional<CaseRecord>>& records,
                                  const CaseTransport& transport);

/// Every process passes the record lines (format_case_record) of the runs it completed; rank 0
/// puts the records of the other processes into `records`, the others receive nothing. Throws
/// std::runtime_error naming the rank on a malformed record.
void gather_records(CaseTransport& transport, const std::string& lines,
                    std::vector<std::optional<CaseRecord>>& records);

/// Like gather_records, but every process receives every other process's records (rank 0
/// gathers them and broadcasts them): a search's optimiser runs on every process and needs
/// every result of a batch (search_command.h).
void share_records(CaseTransport& transport, const std::string& lines,
                   std::vector<std::optional<CaseRecord>>& records);

}  // namespace vsclab
