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
  BatchRunner(const TuningProblem& p, const std::vector<std::size_t>& scenarios,
              const std::filesystem::path& dir, const RunOptions& opt,
              std::vector<EvaluationRow>& rows, TuningProgress& progress)
      : p_(p), scenarios_(scenarios), dir_(dir), opt_(opt), rows_(rows), progress_(progress) {}

  Designs operator()(const Designs& xs) {
    std::vector<std::vector<double>> designs;
    for (const auto& x : xs) designs.push_back(p_.values(x));
    const std::string label = fmt::format("b{:04}", batch_);
    const PreparedStudy ps = p_.cases(designs, scenarios_, label);
    auto records = run_batch(ps, dir_ / "batches" / label, opt_);
    if (!records) throw SearchInterrupted{};
    Designs fitness;
    for (std::size_t d = 0; d < designs.size(); ++d) {
      rows_.push_back({batch_, designs[d], p_.evaluate(*records, d, scenarios_.size())});
      fitness.push_back(rows_.back().eval.fitness);
    }
    ++batch_;
    const EvaluationRow& best = rows_[best_row(rows_)];
    progress_.line.set_note(fmt::format("best {:.6g}{}", best.eval.fitness.front(),
                                        best.eval.feasible() ? "" : " (infeasible)"));
    progress_.line.advance(xs.size());
    if (opt_.on_tune_batch)
      opt_.on_tune_batch(p_.tune().name, progress_.done + rows_.size(), progress_.total,
                         best.eval.fitness.front());
    return fitness;
  }

 private:
  const TuningProblem& p_;
  const std::vector<std::size_t>& scenarios_;
  const std::filesystem::path& dir_;
  const RunOptions& opt_;
  std::vector<EvaluationRow>& rows_;
  TuningProgress& progress_;
  std::size_t batch_ = 0;
};

}  // namespace

void search_designs(const TuningProblem& p, const std::vector<std::size_t>& scenarios,
                    const std::vector<double>& start, const std::filesystem::path& dir,
                    const RunOptions& opt, TuningProgress& progress,
                    std::vector<EvaluationRow>& rows) {
  const TuneConfig& tc = p.tune();
  const std::size_t budget = (tc.budget + tc.batch - 1) / tc.batch * tc.batch;
  const OptimizerSpec spec{
      tc.optimizer, tc.variables.size(), tc.pareto() ? tc.objective.size() : 1, tc.batch,
      tc.seed,      p.unit(start)};
  const std::unique_ptr<Optimizer> optimizer = make_optimizer(spec);
  BatchRunner runner(p, scenarios, dir, opt, rows, progress);
  while (rows.size() < budget && optimizer->step(std::ref(runner))) {
  }
}

void validate_designs(const TuningProblem& p, const std::filesystem::path& dir,
                      const RunOptions& opt, TuneRun& run) {
  const TuneConfig& tc = p.tune();
  if (tc.validation.empty()) return;
  std::vector<std::vector<double>> designs = {p.start(), run.rows[run.best].values};
  for (const auto& d : tc.compare) designs.push_back(d.values);
  const PreparedStudy ps = p.cases(designs, tc.validation_runs, "val");
  auto records = run_batch(ps, dir / "validation", opt);
  if (!records) throw SearchInterrupted{};
  run.validation_start = p.evaluate(*records, 0, tc.validation_runs.size());
  run.validation_best = p.evaluate(*records, 1, tc.validation_runs.size());
  for (std::size_t d = 0; d < tc.compare.size(); ++d)
    run.validation_compare.push_back(p.evaluate(*records, 2 + d, tc.validation_runs.size()));
}

std::size_t evaluations_of(const TuneRun& run) {
  if (run.rounds.empty()) return run.rows.size();
  std::size_t n = 0;
  for (const auto& r : run.rounds) n += r.rows.size();
  return n;
}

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

TuneRun run_tuning(TuningProblem& p, const FalsifyStudy* falsify, const Catalog& catalog,
                   const std::filesystem::path& dir, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const TuneConfig& tc = p.tune();
  const std::size_t rounds = tc.is_adversarial() ? tc.adversarial.rounds : 1;
  const std::size_t total = (tc.budget + tc.batch - 1) / tc.batch * tc.batch * rounds;
  TuneRun run;
  Progress line(opt.progress, tc.name, total, 0);
  line.set_unit("evaluations");
  TuningProgress progress{line, 0, total};
  try {
    if (tc.is_adversarial()) {
      run_adversarial(p, *falsify, catalog, dir, opt, progress, run);
    } else {
      search_designs(p, tc.training_runs, p.start(), dir, opt, progress, run.rows);
      if (tc.pareto()) {
        run.front = pareto_front(run.rows);
        run.best = knee_point(run.rows, run.front);
      } else {
        run.best = best_row(run.rows);
      }
    }
    line.finish();
    validate_designs(p, dir, opt, run);
  } catch (const SearchInterrupted&) {
    line.clear();
    run.interrupted = true;
  }
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace vsclab
