#include "tune/tuning_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "tune/optimizer.h"
#include "vsclab/studies/progress.h"

namespace vsclab {
namespace {

struct Interrupted {};

/// Whether row a dominates row b on the objective terms (all <=, one <).
bool dominates(const EvaluationRow& a, const EvaluationRow& b) {
  bool less = false;
  for (std::size_t k = 0; k < a.eval.terms.size(); ++k) {
    if (a.eval.terms[k] > b.eval.terms[k]) return false;
    less = less || a.eval.terms[k] < b.eval.terms[k];
  }
  return less;
}

/// Evaluates designs of the unit cube as one batch of cases in <dir>/batches/<k>.
class BatchRunner {
 public:
  BatchRunner(const TuningProblem& p, const std::filesystem::path& dir, const RunOptions& opt,
              TuneRun& run, Progress& progress, std::size_t total)
      : p_(p), dir_(dir), opt_(opt), run_(run), progress_(progress), total_(total) {}

  Designs operator()(const Designs& xs) {
    std::vector<std::vector<double>> designs;
    for (const auto& x : xs) designs.push_back(p_.values(x));
    const std::string label = fmt::format("b{:04}", batch_);
    const std::vector<std::size_t>& scenarios = p_.tune().training_runs;
    const PreparedStudy ps = p_.cases(designs, scenarios, label);
    auto records = run_batch(ps, dir_ / "batches" / label, opt_);
    if (!records) throw Interrupted{};
    Designs fitness;
    for (std::size_t d = 0; d < designs.size(); ++d) {
      run_.rows.push_back({batch_, designs[d], p_.evaluate(*records, d, scenarios.size())});
      fitness.push_back(run_.rows.back().eval.fitness);
    }
    ++batch_;
    const EvaluationRow& best = run_.rows[best_row(run_.rows)];
    progress_.set_note(fmt::format("best {:.6g}{}", best.eval.fitness.front(),
                                   best.eval.feasible() ? "" : " (infeasible)"));
    progress_.advance(xs.size());
    if (opt_.on_tune_batch)
      opt_.on_tune_batch(p_.tune().name, run_.rows.size(), total_, best.eval.fitness.front());
    return fitness;
  }

 private:
  const TuningProblem& p_;
  const std::filesystem::path& dir_;
  const RunOptions& opt_;
  TuneRun& run_;
  Progress& progress_;
  std::size_t total_;  // the evaluations planned
  std::size_t batch_ = 0;
};

/// Designs start and best on the validation sweep (one batch in <dir>/validation).
void validate(const TuningProblem& p, const std::filesystem::path& dir, const RunOptions& opt,
              TuneRun& run) {
  const TuneConfig& tc = p.tune();
  if (tc.validation.empty()) return;
  std::vector<std::vector<double>> designs = {run.rows.front().values, run.rows[run.best].values};
  for (const auto& d : tc.compare) designs.push_back(d.values);
  const PreparedStudy ps = p.cases(designs, tc.validation_runs, "val");
  auto records = run_batch(ps, dir / "validation", opt);
  if (!records) throw Interrupted{};
  run.validation_start = p.evaluate(*records, 0, tc.validation_runs.size());
  run.validation_best = p.evaluate(*records, 1, tc.validation_runs.size());
  for (std::size_t d = 0; d < tc.compare.size(); ++d)
    run.validation_compare.push_back(p.evaluate(*records, 2 + d, tc.validation_runs.size()));
}

}  // namespace

std::size_t best_row(const std::vector<EvaluationRow>& rows) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const Evaluation &a = rows[i].eval, &b = rows[best].eval;
    if (a.feasible() != b.feasible() ? a.feasible() : a.fitness.front() < b.fitness.front())
      best = i;
  }
  return best;
}

std::vector<std::size_t> pareto_front(const std::vector<EvaluationRow>& rows) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].eval.feasible()) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < rows.size() && !dominated; ++j)
      dominated = j != i && rows[j].eval.feasible() && dominates(rows[j], rows[i]);
    // A design tried twice (the same terms) stays once: the first.
    for (std::size_t j : front) dominated = dominated || rows[j].eval.terms == rows[i].eval.terms;
    if (!dominated) front.push_back(i);
  }
  return front;
}

std::size_t knee_point(const std::vector<EvaluationRow>& rows,
                       const std::vector<std::size_t>& front) {
  if (front.empty()) return best_row(rows);
  const std::size_t m = rows[front.front()].eval.terms.size();
  std::vector<double> lo(m, std::numeric_limits<double>::infinity()), hi(m, -lo[0]);
  for (std::size_t i : front)
    for (std::size_t k = 0; k < m; ++k) {
      lo[k] = std::min(lo[k], rows[i].eval.terms[k]);
      hi[k] = std::max(hi[k], rows[i].eval.terms[k]);
    }
  std::size_t knee = front.front();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i : front) {
    double d2 = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      const double z = hi[k] > lo[k] ? (rows[i].eval.terms[k] - lo[k]) / (hi[k] - lo[k]) : 0.0;
      d2 += z * z;
    }
    if (d2 < best) best = d2, knee = i;
  }
  return knee;
}

TuneRun run_tuning(const TuningProblem& p, const std::filesystem::path& dir,
                   const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const TuneConfig& tc = p.tune();
  const std::size_t total = (tc.budget + tc.batch - 1) / tc.batch * tc.batch;
  OptimizerSpec spec{
      tc.optimizer, tc.variables.size(), tc.pareto() ? tc.objective.size() : 1, tc.batch,
      tc.seed,      p.unit(p.start())};
  const std::unique_ptr<Optimizer> optimizer = make_optimizer(spec);
  TuneRun run;
  Progress progress(opt.progress, tc.name, total, 0);
  progress.set_unit("evaluations");
  BatchRunner runner(p, dir, opt, run, progress, total);
  try {
    while (run.rows.size() < total && optimizer->step(std::ref(runner))) {
    }
    progress.finish();
    if (tc.pareto()) {
      run.front = pareto_front(run.rows);
      run.best = knee_point(run.rows, run.front);
    } else {
      run.best = best_row(run.rows);
    }
    validate(p, dir, opt, run);
  } catch (const Interrupted&) {
    progress.clear();
    run.interrupted = true;
  }
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace vsclab
