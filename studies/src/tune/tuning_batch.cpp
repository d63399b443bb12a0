// A tuning's batch of cases on the execution layer (tuning_run.h): the runner's own steps —
// plan, resume from the journal, share among the processes, execute on the thread pool — on a
// study of the batch's runs, and every record on every process (the optimiser runs on each).
#include <fmt/format.h>

#include <stdexcept>

#include "execution/process_share.h"
#include "execution/run_execution.h"
#include "execution/run_plan.h"
#include "tune/tuning_run.h"
#include "vsclab/studies/journal.h"
#include "vsclab/studies/transport.h"

namespace vsclab {
namespace {

/// Throws on every process unless each one is about to run the batch rank 0 runs: the
/// optimisers of the processes take their decisions from the same results, so they stay in
/// lockstep unless the processes differ (another binary, another --set).
void check_lockstep(CaseTransport& tp, const RunPlan& plan) {
  if (tp.size() == 1) return;
  std::string mine;
  for (const auto& f : plan.fingerprints) mine += f + "\n";
  const bool differs = tp.any(tp.broadcast(mine) != mine);
  if (differs)
    throw std::runtime_error(
        "vsclab: the MPI processes left lockstep (a batch of rank 0 differs from another "
        "rank's): run the same vsclab and command line on every process");
}

}  // namespace

std::optional<std::vector<CaseRecord>> run_batch(const PreparedStudy& ps,
                                                 const std::filesystem::path& dir,
                                                 const RunOptions& options) {
  SingleProcess single;
  CaseTransport& tp = options.transport ? *options.transport : single;
  const RunPlan plan = plan_runs(ps);
  check_lockstep(tp, plan);
  const std::size_t n = ps.study.runs.size();
  std::vector<std::optional<CaseRecord>> records(n);
  std::size_t resumed = 0;
  std::map<std::size_t, CaseRecord> journal;
  if (std::filesystem::exists(dir / "journal")) journal = Journal::read(dir / "journal");
  for (std::size_t i = 0; i < n; ++i) {
    auto it = journal.find(i);
    if (it != journal.end() && it->second.run == ps.study.runs[i].name &&
        it->second.fingerprint == plan.fingerprints[i]) {
      records[i] = std::move(it->second);
      ++resumed;
    }
  }
  tp.barrier();  // every process has read the journal before any appends to it
  const std::vector<std::size_t> mine = share_of(records, tp);
  RunOptions opt = options;
  opt.progress = false;  // the tuning's own progress line counts evaluations
  opt.quiet = true;
  const Execution ex = execute_runs(ps, plan, mine, dir, opt, tp, resumed, records);
  // Every process stops at the same batch: an interrupted one stops them all.
  if (tp.any(ex.interrupted || ex.completed != mine.size())) return std::nullopt;
  share_records(tp, ex.record_lines, records);
  std::vector<CaseRecord> out;
  for (auto& r : records) out.push_back(std::move(*r));
  return out;
}

}  // namespace vsclab
