#include "tune/tuning_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tune/tuned_study.h"
#include "tune/tuning_figures.h"
#include "vsclab/studies/output_files.h"

namespace vsclab {

std::string statistic_label(const ScenarioStatistic& s) {
  if (s.statistic == "cvar") return fmt::format("cvar{}({})", s.level, s.metric);
  return fmt::format("{}({})", s.statistic, s.metric);
}

std::string evaluation_table(const TuneConfig& tc, const TuneRun& run) {
  std::string r = "evaluation,batch";
  for (const auto& v : tc.variables) r.append(",").append(v.key);
  for (const auto& t : tc.objective) r.append(",").append(statistic_label(t));
  r += ",objective";
  for (const auto& c : tc.constraints) r.append(",").append(statistic_label(c));
  r += ",failures,violation";
  for (std::size_t k = 0; k < run.rows.front().eval.fitness.size(); ++k)
    r += k ? fmt::format(",fitness{}", k + 1) : ",fitness";
  r += ",feasible,best_fitness\n";
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < run.rows.size(); ++i) {
    const EvaluationRow& row = run.rows[i];
    const Evaluation& e = row.eval;
    r += fmt::format("{},{}", i, row.batch);
    for (double x : row.values) r += fmt::format(",{}", x);
    for (double x : e.terms) r += fmt::format(",{}", x);
    r += fmt::format(",{}", e.objective);
    for (double x : e.constraints) r += fmt::format(",{}", x);
    r += fmt::format(",{},{}", e.failures, e.violation);
    for (double x : e.fitness) r += fmt::format(",{}", x);
    best = std::min(best, e.fitness.front());
    r += fmt::format(",{},{}\n", e.feasible() ? 1 : 0, best);
  }
  return r;
}

std::string pareto_table(const TuneConfig& tc, const TuneRun& run) {
  std::string r = "evaluation";
  for (const auto& v : tc.variables) r.append(",").append(v.key);
  for (const auto& t : tc.objective) r.append(",").append(statistic_label(t));
  r += ",knee\n";
  std::vector<std::size_t> front = run.front;
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    return run.rows[a].eval.terms < run.rows[b].eval.terms;
  });
  for (std::size_t i : front) {
    r += fmt::format("{}", i);
    for (double x : run.rows[i].values) r += fmt::format(",{}", x);
    for (double x : run.rows[i].eval.terms) r += fmt::format(",{}", x);
    r += fmt::format(",{}\n", i == run.best ? 1 : 0);
  }
  return r;
}

std::string rounds_table(const TuneConfig& tc, const TuneRun& run) {
  std::string r = "round";
  for (const auto& v : tc.variables) r.append(",").append(v.key);
  r += ",training,objective,feasible";
  for (const auto& k : run.box_keys) r += ",worst." + k;
  r += ",robustness,violation,evaluations,simulations\n";
  for (std::size_t i = 0; i < run.rounds.size(); ++i) {
    const AdversarialRound& a = run.rounds[i];
    const Evaluation& e = a.rows[a.best].eval;
    r += fmt::format("{}", i + 1);
    for (double x : a.rows[a.best].values) r += fmt::format(",{}", x);
    r += fmt::format(",{},{},{}", a.training_values.size(), e.objective, e.feasible() ? 1 : 0);
    for (double x : a.worst) r += fmt::format(",{}", x);
    r += fmt::format(",{},{},{},{}\n", a.robustness, a.violation() ? 1 : 0, a.rows.size(),
                     a.simulations());
  }
  return r;
}

/// An adversarial tune's files: rounds.csv, and per round its evaluations and training set.
void write_round_files(const TuneConfig& tc, const TuneRun& run, const std::filesystem::path& dir) {
  write_file_atomic(dir / "rounds.csv", rounds_table(tc, run));
  for (std::size_t i = 0; i < run.rounds.size(); ++i) {
    const AdversarialRound& a = run.rounds[i];
    const std::filesystem::path round = dir / fmt::format("round{}", i + 1);
    TuneRun one;
    one.rows = a.rows;
    write_file_atomic(round / "evaluations.csv", evaluation_table(tc, one));
    std::string t = "scenario";
    for (const auto& k : run.box_keys) t += "," + k;
    t += "\n";
    for (std::size_t s = 0; s < a.training_values.size(); ++s) {
      t += a.training_names[s];
      for (double x : a.training_values[s]) t += fmt::format(",{}", x);
      t += "\n";
    }
    write_file_atomic(round / "training.csv", t);
  }
}

std::vector<std::string> write_tuning_files(const TuningStudy& study, const TuneConfig& tc,
                                            const TuneRun& run, const std::filesystem::path& dir,
                                            bool plots) {
  write_file_atomic(dir / "evaluations.csv", evaluation_table(tc, run));
  write_file_atomic(dir / "tuned.toml", tuned_study_text(study, tc, run.rows[run.best].values));
  if (!run.rounds.empty()) write_round_files(tc, run, dir);
  std::vector<std::string> figures;
  write_figure(dir, "convergence", convergence_script(tc, run), plots, figures);
  if (tc.pareto()) {
    write_file_atomic(dir / "pareto.csv", pareto_table(tc, run));
    write_figure(dir, "pareto", pareto_script(tc, run), plots, figures);
  }
  for (auto& f : figures) f = tc.name + "/" + f;
  return figures;
}

}  // namespace vsclab
