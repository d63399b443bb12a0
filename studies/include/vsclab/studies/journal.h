#pragma once
/// \file journal.h
/// The journal of a study: one file per process, <out>/journal/runs-<rank>.jsonl, to which each
/// finished run's CaseRecord is appended (and flushed) the moment it finishes. A study that is
/// interrupted keeps its journal; run again, it reads every journal file of the folder and skips
/// the runs whose record is there with the same configuration fingerprint.

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>

#include "vsclab/studies/case_record.h"

namespace vsclab {

class Journal {
 public:
  /// Opens (creating the folder) <dir>/runs-<rank>.jsonl for appending; a last line without
  /// its newline (cut short) is terminated first, so that it is skipped alone.
  Journal(const std::filesystem::path& dir, int rank);
  /// Appends one record line and flushes it; safe to call from several threads.
  void append(const std::string& line);

  /// Every complete record in the journal files of `dir`, by run index (a later line for the
  /// same index wins). Incomplete or malformed lines are skipped and counted in `skipped`.
  static std::map<std::size_t, CaseRecord> read(const std::filesystem::path& dir,
                                                std::size_t* skipped = nullptr);

 private:
  std::filesystem::path path_;
  std::ofstream os_;
  std::mutex mutex_;
};

}  // namespace vsclab
