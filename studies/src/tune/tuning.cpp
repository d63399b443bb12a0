// `vsclab tune` as a library call (tuning.h): load the study with its [[tune]] sections, run each
// tuning (tuning_run), write its files (tuning_outputs) and the report (tuning_report).
#include "vsclab/studies/tuning.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "falsify/falsify_problem.h"
#include "tune/tuning_outputs.h"
#include "tune/tuning_report.h"
#include "tune/tuning_run.h"
#include "tune/tuning_study.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/output_files.h"
#include "vsclab/studies/transport.h"

namespace vsclab {
namespace {

TuneResult result_of(const TuneConfig& tc, const TuneRun& run, const std::filesystem::path& dir) {
  TuneResult r;
  r.name = tc.name;
  r.evaluations = evaluations_of(run);
  for (const auto& v : tc.variables) r.keys.push_back(v.key);
  const Evaluation& e = run.rows[run.best].eval;
  r.best = run.rows[run.best].values;
  r.best_fitness = e.fitness.front();
  r.objective = e.objective;
  r.feasible = e.feasible();
  r.validation_objective = run.validation_best ? run.validation_best->objective
                                               : std::numeric_limits<double>::quiet_NaN();
  r.tuned_file = dir / "tuned.toml";
  return r;
}

}  // namespace

TuningOutcome tune_study(const std::filesystem::path& path, const Catalog& catalog,
                         const std::vector<std::string>& overrides,
                         const std::filesystem::path& out, const RunOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const TuningStudy st = load_tuning_study(path, catalog, overrides);
  if (st.tunes.empty())
    throw ConfigError(
        fmt::format("{}: the study has no [[tune]] section (docs/tuning.md)", path.string()));
  SingleProcess single;
  CaseTransport& tp = options.transport ? *options.transport : single;
  const bool writer = tp.rank() == 0;  // under mpirun every process tunes, rank 0 writes
  // Every [[tune]] is checked before the first one runs, so that a mistake in any of them stops
  // the study before anything is simulated: its problem is built (a bound its parameter does not
  // accept is a ConfigError of the TuningProblem), and an adversarial tune's box too (its faces
  // are values the base run accepts). Adversarial tunes falsify their designs: the study loaded
  // for it, once.
  std::unique_ptr<FalsifyStudy> falsify;
  std::vector<std::unique_ptr<TuningProblem>> problems;
  for (const TuneConfig& tc : st.tunes) {
    if (tc.is_adversarial()) {
      if (!falsify)
        falsify = std::make_unique<FalsifyStudy>(load_falsify_study(path, catalog, overrides));
      const FalsifyProblem box(*falsify, falsify->falsifies.at(tc.adversarial.falsify_index),
                               catalog);
    }
    problems.push_back(std::make_unique<TuningProblem>(st, tc, catalog));
  }
  TuningOutcome outcome;
  std::vector<TuneRun> runs;
  std::vector<std::vector<std::string>> figures;
  // The report of an earlier tuning in this folder goes first: an interrupted one leaves none.
  if (writer) {
    create_output_folder(out);
    std::filesystem::remove(out / "tuning.md");
  }
  for (std::size_t i = 0; i < st.tunes.size(); ++i) {
    const TuneConfig& tc = st.tunes[i];
    const std::filesystem::path dir = out / tc.name;
    if (writer) {
      if (options.fresh) std::filesystem::remove_all(dir);
      create_output_folder(dir);
    }
    tp.barrier();  // the folder is ready before any process writes a journal into it
    runs.push_back(run_tuning(*problems[i], falsify.get(), catalog, dir, options));
    problems[i].reset();  // its cases' simulators are not needed any more
    if (runs.back().interrupted) {
      outcome.interrupted = true;
      return outcome;
    }
    figures.push_back(writer ? write_tuning_files(st, tc, runs.back(), dir, options.plots)
                             : std::vector<std::string>{});
    outcome.tunes.push_back(result_of(tc, runs.back(), dir));
  }
  if (writer) write_file_atomic(out / "tuning.md", tuning_report(st, runs, figures));
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return outcome;
}

double tuning_objective(const std::filesystem::path& path, const Catalog& catalog,
                        const std::string& tune, const StudyOutcome& outcome) {
  const TuningStudy st = load_tuning_study(path, catalog, {});
  for (const TuneConfig& tc : st.tunes) {
    if (tc.name != tune) continue;
    std::vector<const RunResult*> runs;
    for (std::size_t i : tc.training_runs) runs.push_back(&outcome.runs.at(i).result);
    return evaluate_scenarios(tc, runs).objective;
  }
  throw ConfigError(fmt::format("{}: no [[tune]] named \"{}\"", path.string(), tune));
}

}  // namespace vsclab
