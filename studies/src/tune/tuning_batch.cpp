// A tuning's batch of cases on the execution layer (tuning_run.h): the runner's own steps —
// plan, resume from the journal, execute on the thread pool — on a study of the batch's runs.
#include <fmt/format.h>

#include "execution/run_execution.h"
#include "execution/run_plan.h"
#include "tune/tuning_run.h"
#include "vsclab/studies/journal.h"
#include "vsclab/studies/transport.h"

namespace vsclab {

std::optional<std::vector<CaseRecord>> run_batch(const PreparedStudy& ps,
                                                 const std::filesystem::path& dir,
                                                 const RunOptions& options) {
  const RunPlan plan = plan_runs(ps);
  const std::size_t n = ps.study.runs.size();
  std::vector<std::optional<CaseRecord>> records(n);
  std::vector<std::size_t> mine;
  std::map<std::size_t, CaseRecord> journal;
  if (std::filesystem::exists(dir / "journal")) journal = Journal::read(dir / "journal");
  for (std::size_t i = 0; i < n; ++i) {
    auto it = journal.find(i);
    if (it != journal.end() && it->second.run == ps.study.runs[i].name &&
        it->second.fingerprint == plan.fingerprints[i])
      records[i] = std::move(it->second);
    else
      mine.push_back(i);
  }
  RunOptions opt = options;
  opt.progress = false;  // the tuning's own progress line counts evaluations
  opt.quiet = true;
  SingleProcess alone;
  const Execution ex = execute_runs(ps, plan, mine, dir, opt, alone, n - mine.size(), records);
  if (ex.interrupted || ex.completed != mine.size()) return std::nullopt;
  std::vector<CaseRecord> out;
  for (auto& r : records) out.push_back(std::move(*r));
  return out;
}

}  // namespace vsclab
