// `vsclab falsify` as a library call (falsify.h): load the study with its [[falsify]] sections,
// run each search and its baseline (falsify_run), write its files and rerun the worst scenario
// (falsify_outputs), then the report.
#include "vsclab/studies/falsify.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "falsify/falsify_outputs.h"
#include "falsify/falsify_problem.h"
#include "falsify/falsify_run.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/output_files.h"
#include "vsclab/studies/transport.h"

namespace vsclab {
namespace {

FalsifyResult result_of(const FalsifyProblem& p, const FalsifyRun& run, double rerun,
                        const std::filesystem::path& dir) {
  FalsifyResult r;
  r.name = p.config().name;
  const FalsifyRow* worst = nullptr;
  for (const auto& s : run.searches) {
    const FalsifyRow& w = s.rows[s.worst];
    r.searches.push_back(s.name);
    r.worst.push_back(p.config().specification >= 0 ? -w.badness : w.badness);
    r.evaluations.push_back(s.rows.size());
    if (!worst || w.badness > worst->badness) worst = &w;
  }
  for (const auto& k : p.config().keys) r.keys.push_back(k.param.key);
  r.worst_values = worst->values;
  r.rerun = p.config().specification >= 0 ? -rerun : rerun;
  r.worst_file = dir / "worst.toml";
  return r;
}

}  // namespace

FalsifyOutcome falsify_study(const std::filesystem::path& path, const Catalog& catalog,
                             const std::vector<std::string>& overrides,
                             const std::filesystem::path& out, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const FalsifyStudy st = load_falsify_study(path, catalog, overrides);
  if (st.falsifies.empty())
    throw ConfigError(fmt::format(
        "{}: the study has no [[falsify]] section (docs/falsification.md)", path.string()));
  std::vector<FalsifyProblem> problems;
  for (const FalsifyConfig& fc : st.falsifies) problems.emplace_back(st, fc, catalog);
  FalsifyOutcome outcome;
  std::string report = fmt::format("# Falsification: {}\n\n", st.prepared.study.name);
  if (!st.prepared.study.description.empty()) report += st.prepared.study.description + "\n\n";
  SingleProcess single;
  CaseTransport& tp = options.transport ? *options.transport : single;
  const bool writer = tp.rank() == 0;  // under mpirun every process searches, rank 0 writes
  // The report of an earlier search in this folder goes first: an interrupted one leaves none.
  if (writer) {
    create_output_folder(out);
    std::filesystem::remove(out / "falsify.md");
  }
  for (const FalsifyProblem& p : problems) {
    const std::filesystem::path dir = out / p.config().name;
    if (writer) {
      if (options.fresh) std::filesystem::remove_all(dir);
      create_output_folder(dir);
    }
    tp.barrier();  // the folder is ready before any process writes a journal into it
    const FalsifyRun run = run_falsify(p, dir, options);
    if (run.interrupted) {
      outcome.interrupted = true;
      return outcome;
    }
    double rerun = std::nan("");
    if (writer) {  // rank 0 alone reruns the worst scenario: one run
      RunOptions alone = options;
      alone.transport = nullptr;
      rerun = write_falsify_files(st, p, run, dir, catalog, alone);
      report += falsify_section(p, run, rerun);
    }
    outcome.falsifies.push_back(result_of(p, run, rerun, dir));
  }
  if (writer) write_file_atomic(out / "falsify.md", report);
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return outcome;
}

}  // namespace vsclab
