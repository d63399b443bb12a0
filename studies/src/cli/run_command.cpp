#include "cli/run_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <thread>

#include "analyze/report_predictions.h"
#include "cli/stop_signals.h"
#include "vsclab/studies/progress.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

RunOptions run_options(const RunArgs& a, CaseTransport* transport) {
  const bool rank0 = !transport || transport->rank() == 0;
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int per_node = transport ? transport->local_size() : 1;
  RunOptions opt;
  opt.plots = !a.no_plots;
  opt.quiet = a.quiet || !rank0;
  opt.progress = !a.quiet && stderr_is_terminal() && rank0;
  opt.threads = a.threads > 0 ? a.threads : std::max(1, hw / per_node);
  opt.fresh = a.fresh;
  opt.ensemble = !a.no_ensemble;
  opt.transport = transport;
  return opt;
}

/// The first line of a run: what runs where, on how many threads and processes.
void print_start(const Study& st, const fs::path& out, const RunOptions& opt) {
  const std::string processes =
      opt.transport ? fmt::format(" x {} MPI processes", opt.transport->size()) : "";
  fmt::print("study {}: {} run(s) -> {}  ({} thread{}{})\n", st.name, st.runs.size(), out.string(),
             opt.threads, opt.threads > 1 ? "s" : "", processes);
}

int report_interrupted(const Study& st, const StudyOutcome& o, const fs::path& out) {
  fmt::print(stderr,
             "vsclab: interrupted: {} of {} run(s) complete in {} ({} resumed, {} simulated now; "
             "each has its record in {}/journal, and its .csv and .json if it writes signals); "
             "no summary.json or report was written: run the same command again to complete "
             "the study (--fresh to start over)\n",
             o.runs.size(), st.runs.size(), out.string(), o.resumed, o.computed, out.string());
  return 130;
}

/// The closing lines of a complete study on rank 0, and the exit code.
int report_complete(const StudyOutcome& o, const fs::path& out, bool quiet, bool alone) {
  if (!quiet) {
    if (o.resumed)
      fmt::print("resumed {} run(s) from {}; simulated {}\n", o.resumed, (out / "journal").string(),
                 o.computed);
    fmt::print(
        "simulation wall time {:.3f} s (sum over the runs simulated by {}), elapsed {:.3f} s; "
        "summary: {}\n",
        o.simulation_wall_time_s, alone ? "this process" : "rank 0", o.wall_time_s,
        (out / "summary.json").string());
  }
  if (o.all_ok()) return 0;
  for (const auto& r : o.runs)
    if (!r.result.ok && !r.failure_allowed)
      fmt::print(stderr, "vsclab: run {} failed: {}\n", r.name, r.result.reason);
  return 1;
}

}  // namespace

int run_command(const RunArgs& a, const Catalog& catalog, const TransportFactory& make_transport,
                int* argc, char*** argv) {
  const PreparedStudy ps = load_study(a.study_file, catalog, a.sets);
  const fs::path out =
      a.out_dir.empty() ? fs::path("results") / ps.study.name : fs::path(a.out_dir);
  const std::unique_ptr<CaseTransport> transport =
      make_transport ? make_transport(argc, argv) : nullptr;
  const bool rank0 = !transport || transport->rank() == 0;
  RunOptions opt = run_options(a, transport.get());
  if (rank0) opt.report_predictions = report_predictions(ps);
  if (!opt.quiet) print_start(ps.study, out, opt);
  opt.cancel = install_stop_signals();
  StudyOutcome o;
  try {
    o = run_study(ps, out, opt);
  } catch (const std::exception& e) {
    if (transport && transport->size() > 1) {  // the other processes would wait for this one
      fmt::print(stderr, "vsclab: error: {}\n", e.what());
      transport->abort_job(1);
    }
    throw;
  }
  if (o.interrupted) return rank0 ? report_interrupted(ps.study, o, out) : 130;
  if (!rank0) return 0;
  return report_complete(o, out, a.quiet, !transport);
}

}  // namespace vsclab
