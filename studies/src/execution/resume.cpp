#include "execution/resume.h"

#include <string>

#include "vsclab/studies/journal.h"
#include "vsclab/studies/output_files.h"

namespace vsclab {

bool prepare_folder(const Study& st, const std::filesystem::path& out, bool fresh,
                    CaseTransport& tp) {
  const std::filesystem::path journal_dir = out / "journal";
  create_output_folder(out);
  std::error_code ec;
  const bool can_resume = !fresh && !std::filesystem::exists(out / "summary.json", ec) &&
                          std::filesystem::is_directory(journal_dir, ec);
  const bool afresh = tp.any(!can_resume);
  if (tp.rank() == 0) {
    for (const std::string& stale : {std::string("summary.json"), st.report.file})
      std::filesystem::remove(out / stale);
    if (afresh) std::filesystem::remove_all(journal_dir);
  }
  tp.barrier();
  return afresh;
}

std::size_t resume_from_journal(const Study& st, const RunPlan& plan,
                                const std::filesystem::path& out,
                                std::vector<std::optional<CaseRecord>>& records) {
  std::size_t resumed = 0;
  std::error_code ec;
  auto exists = [&](const std::string& file) { return std::filesystem::exists(out / file, ec); };
  for (auto& [i, rec] : Journal::read(out / "journal")) {
    if (i >= st.runs.size() || rec.run != st.runs[i].name ||
        rec.fingerprint != plan.fingerprints[i])
      continue;
    if (st.runs[i].write_signals && (!exists(rec.run + ".csv") || !exists(rec.run + ".json")))
      continue;
    records[i] = std::move(rec);
    ++resumed;
  }
  return resumed;
}

}  // namespace vsclab
