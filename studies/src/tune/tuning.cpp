// `vsclab tune` as a library call (tuning.h): load the study with its [[tune]] sections, run each
// tuning (tuning_run), write its files (tuning_outputs) and the report (tuning_report).
#include "vsclab/studies/tuning.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "tune/tuning_outputs.h"
#include "tune/tuning_report.h"
#include "tune/tuning_run.h"
#include "tune/tuning_study.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/output_files.h"

namespace vsclab {
namespace {

TuneResult result_of(const TuneConfig& tc, const TuneRun& run, const std::filesystem::path& dir) {
  TuneResult r;
  r.name = tc.name;
  r.evaluations = run.rows.size();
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
  TuningOutcome outcome;
  std::vector<TuneRun> runs;
  std::vector<std::vector<std::string>> figures;
  for (const TuneConfig& tc : st.tunes) {
    const std::filesystem::path dir = out / tc.name;
    if (options.fresh) std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const TuningProblem problem(st, tc, catalog);
    runs.push_back(run_tuning(problem, dir, options));
    if (runs.back().interrupted) {
      outcome.interrupted = true;
      return outcome;
    }
    figures.push_back(write_tuning_files(st, tc, runs.back(), dir, options.plots));
    outcome.tunes.push_back(result_of(tc, runs.back(), dir));
  }
  write_file_atomic(out / "tuning.md", tuning_report(st, runs, figures));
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
