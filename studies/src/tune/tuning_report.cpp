#include "tune/tuning_report.h"

#include <fmt/format.h>

#include <cmath>

#include "certify/certificate_report.h"
#include "tune/tuning_outputs.h"

namespace vsclab {
namespace {

std::string num(double x) { return std::isnan(x) ? "—" : fmt::format("{:.6g}", x); }

std::string summary_table(const TuningStudy& st, const std::vector<TuneRun>& runs) {
  std::string r =
      "| tune | optimizer | evaluations | training objective | validation objective | "
      "validation median | validation p95 | validation worst | validation failures | "
      "feasible (training) |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const TuneConfig& tc = st.tunes[i];
    const Evaluation& e = runs[i].rows[runs[i].best].eval;
    const auto& v = runs[i].validation_best;
    r += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", tc.name, tc.optimizer,
                     evaluations_of(runs[i]), num(e.objective), v ? num(v->objective) : "—",
                     v ? num(v->median) : "—", v ? num(v->p95) : "—", v ? num(v->worst) : "—",
                     v ? fmt::format("{}", v->failures) : "—", e.feasible() ? "yes" : "no");
  }
  return r + "\n";
}

/// Where a tuned value lies against its variable's bounds: "min", "max" or "" (inside). A
/// value within 1e-3 of the search range (on its scale) of a bound counts as at that bound: the
/// optimizer pressed against it, and the best design may lie beyond.
std::string active_bound(const DesignVariable& v, double x) {
  const auto pos = [&](double y) { return v.log ? std::log(y) : y; };
  const double u = (pos(x) - pos(v.min)) / (pos(v.max) - pos(v.min));
  const double lo = v.integer ? std::ceil(v.min) : v.min,
               hi = v.integer ? std::floor(v.max) : v.max;
  if (x <= lo || u <= 1e-3) return "min";
  if (x >= hi || u >= 1.0 - 1e-3) return "max";
  return "";
}

std::string variables_table(const TuneConfig& tc, const TuneRun& run) {
  std::string r =
      "| variable | bounds | scale | start | tuned | at a bound |\n|---|---|---|---:|---:|---|\n";
  std::string warnings;
  for (std::size_t k = 0; k < tc.variables.size(); ++k) {
    const DesignVariable& v = tc.variables[k];
    const double x = run.rows[run.best].values[k];
    const std::string bound = active_bound(v, x);
    r += fmt::format("| `{}` | [{}, {}] | {}{} | {} | {} | {} |\n", v.key, v.min, v.max,
                     v.log ? "log" : "linear", v.integer ? ", integer" : "",
                     num(run.rows.front().values[k]), num(x),
                     bound.empty() ? "" : "**" + bound + "**");
    if (!bound.empty())
      warnings += fmt::format("{}`{}` = {} (its {} {})", warnings.empty() ? "" : "; ", v.key,
                              num(x), bound, bound == "min" ? v.min : v.max);
  }
  r += "\n";
  if (!warnings.empty())
    r += fmt::format(
        "**Active bounds**: {}. The tuned design is at the edge of the search box there, so the "
        "best design may lie outside it: widen that bound and tune again, or keep the bound "
        "if it is a limit of the hardware.\n\n",
        warnings);
  return r;
}

/// One row of the side-by-side table: a value of the four evaluations.
template <class F>
std::string side_row(const std::string& label, const TuneRun& run, F value) {
  const Evaluation *ts = &run.rows.front().eval, *tb = &run.rows[run.best].eval;
  const Evaluation* vs = run.validation_start ? &*run.validation_start : nullptr;
  const Evaluation* vb = run.validation_best ? &*run.validation_best : nullptr;
  return fmt::format("| {} | {} | {} | {} | {} |\n", label, value(*ts), vs ? value(*vs) : "—",
                     value(*tb), vb ? value(*vb) : "—");
}

/// The tuned design's chattering in words, on its training scenarios, against the start's. A
/// line in the error's spectrum (chatter_frequency_hz) with a command that does not vary is the
/// plant's own excitation (the pantograph's span frequency), not the law's chattering.
std::string chattering_note(const TuneRun& run) {
  const Evaluation &s = run.rows.front().eval, &t = run.rows[run.best].eval;
  const std::size_t finished = t.scenarios - t.failures;
  const std::string tv =
      fmt::format("the command's median total variation is {} [u]/s, worst {} (start: {} and {})",
                  num(t.command_tv_median), num(t.command_tv_worst), num(s.command_tv_median),
                  num(s.command_tv_worst));
  if (t.chattering == 0)
    return fmt::format(
        "Chattering: no chatter frequency in the tuned design's {} finished training scenarios; "
        "{}.\n\n",
        finished, tv);
  if (t.command_tv_worst == 0.0)
    return fmt::format(
        "Chattering: none from the law, whose command is constant; the error has a spectral line "
        "(median {} Hz) in {} of the {} finished training scenarios: the plant's own "
        "excitation.\n\n",
        num(t.chatter_hz_median), t.chattering, finished);
  return fmt::format(
      "**Chattering**: the tuned design's error has a spectral line (chatter_frequency_hz, median "
      "{} Hz) in {} of its {} finished training scenarios (the start's: {}), and {}. The "
      "objective does not see chattering: constrain `command_tv_per_s` if it matters.\n\n",
      num(t.chatter_hz_median), t.chattering, finished, s.chattering, tv);
}

std::string side_by_side(const TuneConfig& tc, const TuneRun& run) {
  std::string r =
      "| | start, training | start, validation | tuned, training | tuned, validation |\n"
      "|---|---:|---:|---:|---:|\n";
  r += side_row("scenarios", run,
                [](const Evaluation& e) { return fmt::format("{}", e.scenarios); });
  r += side_row("objective", run, [](const Evaluation& e) { return num(e.objective); });
  for (std::size_t k = 0; k < tc.objective.size() && tc.objective.size() > 1; ++k)
    r += side_row(statistic_label(tc.objective[k]), run,
                  [k](const Evaluation& e) { return num(e.terms[k]); });
  const std::string m = tc.objective.front().metric;
  r += side_row("median " + m, run, [](const Evaluation& e) { return num(e.median); });
  r += side_row("p95 " + m, run, [](const Evaluation& e) { return num(e.p95); });
  r += side_row("worst " + m, run, [](const Evaluation& e) { return num(e.worst); });
  for (std::size_t k = 0; k < tc.constraints.size(); ++k)
    r += side_row(
        fmt::format("{} (≤ {})", statistic_label(tc.constraints[k]), tc.constraints[k].bound), run,
        [k](const Evaluation& e) { return num(e.constraints[k]); });
  r += side_row("scenarios chattering (chatter_frequency_hz found)", run,
                [](const Evaluation& e) { return fmt::format("{}", e.chattering); });
  r += side_row("median chatter_frequency_hz [Hz]", run,
                [](const Evaluation& e) { return num(e.chatter_hz_median); });
  r += side_row("median command_tv_per_s [u]/s", run,
                [](const Evaluation& e) { return num(e.command_tv_median); });
  r += side_row("worst command_tv_per_s [u]/s", run,
                [](const Evaluation& e) { return num(e.command_tv_worst); });
  r += side_row("failed scenarios", run,
                [](const Evaluation& e) { return fmt::format("{}", e.failures); });
  r += side_row("feasible", run, [](const Evaluation& e) { return e.feasible() ? "yes" : "no"; });
  return r + "\n" + chattering_note(run);
}

/// Each specification's certificate for the designs of the validation table.
std::string validation_certificates(const TuneConfig& tc, const TuneRun& run) {
  std::string r;
  for (std::size_t s = 0; s < tc.specifications.size(); ++s) {
    std::vector<std::pair<std::string, SpecTally>> rows;
    rows.emplace_back("start", run.validation_start->specifications[s]);
    for (std::size_t d = 0; d < tc.compare.size(); ++d)
      rows.emplace_back(tc.compare[d].name, run.validation_compare[d].specifications[s]);
    rows.emplace_back("tuned", run.validation_best->specifications[s]);
    r += certificate_table(tc.specifications[s],
                           fmt::format("the validation set (sweep `{}`)", tc.validation), rows);
  }
  return r;
}

/// The designs on the validation set: the start, the compared ones, the tuned one.
std::string validation_table(const TuneConfig& tc, const TuneRun& run) {
  if (!run.validation_best) return "";
  const std::string m = tc.objective.front().metric;
  std::string r = fmt::format(
      "On the validation set ({} scenarios), `{}`:\n\n| design | values | objective | median | "
      "p95 | worst | failed | feasible |\n|---|---|---:|---:|---:|---:|---:|---|\n",
      run.validation_best->scenarios, m);
  auto row = [&](const std::string& name, const std::vector<double>& v, const Evaluation& e) {
    std::string vals;
    for (std::size_t k = 0; k < v.size(); ++k)
      vals += fmt::format("{}{} = {}", k ? ", " : "", tc.variables[k].key, num(v[k]));
    r += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", name, vals, num(e.objective),
                     num(e.median), num(e.p95), num(e.worst), e.failures,
                     e.feasible() ? "yes" : "no");
  };
  row("start", run.rows.front().values, *run.validation_start);
  for (std::size_t d = 0; d < tc.compare.size(); ++d)
    row(tc.compare[d].name, tc.compare[d].values, run.validation_compare[d]);
  row("tuned", run.rows[run.best].values, *run.validation_best);
  return r + "\n" + validation_certificates(tc, run);
}

/// Adversarial tuning: the rounds, why they stopped, and the simulations they took.
std::string rounds_section(const TuneConfig& tc, const TuneRun& run) {
  if (run.rounds.empty()) return "";
  const AdversarialConfig& ad = tc.adversarial;
  std::string r = fmt::format(
      "Adversarial tuning: after each round's tuning, falsify `{}` searches for a scenario of its "
      "box that violates its specification for the round's design ({} scenarios, seed + round − "
      "1); the worst one found joins the training set of the next round. At most {} rounds.\n\n"
      "| round | design | training scenarios | objective | worst ρ found | violation | "
      "evaluations | simulations |\n|---:|---|---:|---:|---:|---|---:|---:|\n",
      ad.falsify, ad.budget, ad.rounds);
  std::size_t total = 0;
  for (std::size_t i = 0; i < run.rounds.size(); ++i) {
    const AdversarialRound& a = run.rounds[i];
    std::string design;
    for (std::size_t k = 0; k < tc.variables.size(); ++k)
      design += fmt::format("{}{} = {}", k ? ", " : "", tc.variables[k].key,
                            num(a.rows[a.best].values[k]));
    total += a.simulations();
    r +=
        fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", i + 1, design,
                    a.training_values.size(), num(a.rows[a.best].eval.objective), num(a.robustness),
                    a.violation() ? "yes" : "no", a.rows.size(), a.simulations());
  }
  const AdversarialRound& last = run.rounds.back();
  r += fmt::format(
      "\nStopped after round {}: {}. The tuned design is that round's. Simulations in all: {} "
      "(each round's evaluations × its training scenarios, and the scenarios falsified; the "
      "validation apart). Every round: `{}/rounds.csv`, `{}/round<k>/evaluations.csv` and "
      "`training.csv`.\n\n",
      run.rounds.size(),
      last.violation() ? "the cap on rounds, with a violation left (the last worst scenario was "
                         "not trained on)"
                       : "the falsifier found no violation within its budget",
      total, tc.name, tc.name);
  return r;
}

std::string setup(const TuneConfig& tc, const TuneRun& run) {
  std::string terms;
  for (const auto& t : tc.objective)
    terms += fmt::format("{}{}{}", terms.empty() ? "" : " + ",
                         t.weight == 1.0 ? "" : fmt::format("{}·", t.weight), statistic_label(t));
  std::string cons;
  for (const auto& c : tc.constraints)
    cons += fmt::format("{}{} ≤ {}", cons.empty() ? "" : ", ", statistic_label(c), c.bound);
  std::size_t feasible = 0;
  for (const auto& r : run.rows) feasible += r.eval.feasible() ? 1 : 0;
  return fmt::format(
      "Optimizer `{}`, budget {} evaluations in batches of {} (seed {}); {} evaluations made, "
      "{} feasible{}; wall time of this invocation {:.1f} s (runs in the batches' journals are not "
      "simulated again).\n\nTraining: sweep `{}` ({} scenarios{}); validation: {}.\n\n"
      "Objective{}: {}; constraints: {} and no failed scenario, as a penalty of {} per unit of "
      "violation and per failed scenario.\n\n",
      tc.optimizer, tc.budget, tc.batch, tc.seed, run.rows.size(), feasible,
      run.rounds.empty() ? "" : " (in the last round)", run.wall_time_s, tc.training,
      tc.training_runs.size(),
      run.rounds.empty()
          ? std::string()
          : fmt::format(", and {} added by the rounds before the last", run.rounds.size() - 1),
      tc.validation.empty()
          ? std::string("none")
          : fmt::format("sweep `{}` ({} scenarios{})", tc.validation, tc.validation_runs.size(),
                        tc.widened_validation
                            ? ", drawn from its own distributions of the training keys"
                            : ""),
      tc.pareto() ? "s (each term one objective of the front)" : "", terms,
      cons.empty() ? "none" : cons, tc.penalty);
}

}  // namespace

std::string tuning_report(const TuningStudy& st, const std::vector<TuneRun>& runs,
                          const std::vector<std::vector<std::string>>& figures) {
  std::string r =
      fmt::format("# Tuning: {}\n\n{}\n\n", st.prepared.study.name, st.prepared.study.description);
  r += summary_table(st, runs);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const TuneConfig& tc = st.tunes[i];
    const TuneRun& run = runs[i];
    r += fmt::format("## Tune `{}`\n\n", tc.name) + setup(tc, run);
    r += rounds_section(tc, run);
    r += variables_table(tc, run) + side_by_side(tc, run) + validation_table(tc, run);
    if (run.validation_best)
      r += fmt::format(
          "Generalization gap of the tuned design (validation − training objective): {}.\n\n",
          num(run.validation_best->objective - run.rows[run.best].eval.objective));
    if (tc.pareto())
      r += fmt::format(
          "Pareto front: {} non-dominated feasible designs in `{}/pareto.csv`; the "
          "knee point (evaluation {}) is the tuned design.\n\n",
          run.front.size(), tc.name, run.best);
    r += fmt::format(
        "Every evaluation: `{0}/evaluations.csv`; the tuned study: `{0}/tuned.toml`."
        "\n\n",
        tc.name);
    for (const auto& f : figures[i]) r += fmt::format("![{}]({})\n\n", f, f);
  }
  return r;
}

}  // namespace vsclab
