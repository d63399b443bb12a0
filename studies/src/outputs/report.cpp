#include "vsclab/studies/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "outputs/report_sweeps.h"
#include "outputs/report_text.h"
#include "study/metric_set.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

std::size_t run_index(const Study& st, const std::string& name) {
  for (std::size_t i = 0; i < st.runs.size(); ++i)
    if (st.runs[i].name == name) return i;
  return st.runs.size();
}

/// Whether a run of the study file (not a sweep's case) satisfies `pred`.
template <class Pred>
bool any_file_run(const Study& st, Pred pred) {
  return std::any_of(st.runs.begin(), st.runs.end(),
                     [&](const RunConfig& rc) { return rc.sweep.empty() && pred(rc); });
}

std::string header_section(const Study& st) {
  std::string r;
  r += fmt::format("# {}\n\n", st.report.title.empty() ? "Study " + st.name : st.report.title);
  if (!st.description.empty()) r += st.description + "\n\n";
  // The pantograph's unit is named only where a run controls the pantograph.
  const bool pantograph = std::any_of(st.runs.begin(), st.runs.end(), [](const RunConfig& rc) {
    return rc.plant.type == Pantograph::kName;
  });
  r += fmt::format(
      "Produced by `vsclab run {}` (study `{}`). Metrics are evaluated on the true plant output "
      "over each run's evaluation window; units: [y] is the unit of the controlled output{}, "
      "see docs/metrics.md.\n\n",
      st.source.generic_string(), st.name,
      pantograph ? " (N for the pantograph's contact force)" : "");
  return r;
}

/// A metric's cell in the runs table: a fraction (unit 1, "fraction" in its name) in per cent;
/// "—" for NaN and for a run that does not report the metric.
std::string metric_cell(const MetricDescription& metric, double v) {
  const bool fraction = metric.unit == "1" && metric.name.find("fraction") != std::string::npos;
  if (!fraction) return report_number(v);
  return std::isnan(v) ? "—" : fmt::format("{:.3g} %", 100.0 * v);
}

/// The runs of the study file (not the cases of sweeps) with the report's metrics; each column's
/// unit is the one its runs declare (metric_descriptions()).
std::string runs_table(const PreparedStudy& ps, const StudyOutcome& outcome) {
  const Study& st = ps.study;
  const MetricSet known(ps);
  std::vector<const MetricDescription*> cols;
  for (const auto& m : st.report.metrics) cols.push_back(known.find(m));  // checked when loaded
  // The "paper" column only when a run says what a paper reports.
  const bool paper = any_file_run(st, [](const RunConfig& rc) { return !rc.paper.empty(); });
  std::string r = "## Runs\n\n| run | status |";
  for (const auto* m : cols) r += fmt::format(" {} {} |", m->name, m->unit);
  r += paper ? " paper |\n|---|---|" : "\n|---|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) r += "---:|";
  r += paper ? "---|\n" : "\n";
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (!st.runs[i].sweep.empty()) continue;
    const RunResult& res = outcome.runs[i].result;
    r += fmt::format("| {} | {} |", st.runs[i].name, res.ok ? "ok" : "failed");
    for (const auto* m : cols) r += " " + metric_cell(*m, res.metrics.value(m->name)) + " |";
    r += paper ? fmt::format(" {} |\n", escape_pipes(st.runs[i].paper)) : "\n";
  }
  return r + "\n";
}

/// One line per run of the study file: its description, step, stepper, window and failure.
std::string run_list(const Study& st, const StudyOutcome& outcome) {
  std::string r;
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const auto& rc = st.runs[i];
    if (!rc.sweep.empty()) continue;
    r += fmt::format("- **{}**: {}", rc.name,
                     rc.description.empty() ? "(no description)" : rc.description);
    r += fmt::format(" — h = {} s, {}, window t ≥ {} s", rc.settings.step_s, rc.settings.stepper,
                     rc.settings.t_eval_start_s);
    const RunResult& res = outcome.runs[i].result;
    if (!res.ok) r += fmt::format(". **Failed**: {}", res.reason);
    r += "\n";
  }
  return r + "\n";
}

/// The observed order of convergence from step ha to step hb: log(a / b) / log(ha / hb).
std::string observed_order(double a, double b, double ha, double hb) {
  return report_number(std::log(a / b) / std::log(ha / hb));
}

/// Without a reference run: the metric, its ratio to the previous row's and the order.
std::string convergence_metric_table(const ConvergenceConfig& c,
                                     const std::vector<ConvergenceRow>& rows) {
  std::string r = fmt::format(
      "| run | step h [s] | {} | ratio to previous | observed order log(ratio)/log(h ratio) |\n",
      c.metric);
  r += "|---|---:|---:|---:|---:|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& w = rows[k];
    if (k == 0) {
      r += fmt::format("| {} | {} | {} | | |\n", w.run, w.step_s, report_number(w.metric));
      continue;
    }
    const auto& p = rows[k - 1];
    r += fmt::format("| {} | {} | {} | {} | {} |\n", w.run, w.step_s, report_number(w.metric),
                     report_number(p.metric / w.metric),
                     observed_order(p.metric, w.metric, p.step_s, w.step_s));
  }
  return r;
}

/// With a reference run: the difference of the signal from the reference's (max, RMS) and the
/// metric, each with its order from the previous row when both rows finished.
std::string convergence_reference_table(const Study& st, const ConvergenceConfig& c,
                                        const std::vector<ConvergenceRow>& rows) {
  std::string r =
      fmt::format("Reference: run `{}` (h = {} s); `{}` compared at the times both record.\n\n",
                  c.reference, st.runs[run_index(st, c.reference)].settings.step_s, c.signal);
  r += fmt::format(
      "| run | stepper | step h [s] | max abs(Δ{}) | RMS Δ{} | order (max) | {} | order ({}) |\n",
      c.signal, c.signal, c.metric, c.metric);
  r += "|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& w = rows[k];
    std::string max_order, metric_order;
    if (k > 0 && rows[k - 1].ok && w.ok) {
      const auto& p = rows[k - 1];
      max_order = observed_order(p.max_diff, w.max_diff, p.step_s, w.step_s);
      metric_order = observed_order(p.metric, w.metric, p.step_s, w.step_s);
    }
    r += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", w.run, w.stepper, w.step_s,
                     w.ok ? report_number(w.max_diff) : "failed", report_number(w.rms_diff),
                     max_order, report_number(w.metric), metric_order);
  }
  return r;
}

std::string convergence_section(const PreparedStudy& ps, const StudyOutcome& outcome,
                                const ConvergenceConfig& c) {
  std::string r =
      fmt::format("## {}\n\n", c.title.empty() ? "Convergence of " + c.metric : c.title);
  const auto rows = convergence_rows(ps, outcome, c);
  r += c.reference.empty() ? convergence_metric_table(c, rows)
                           : convergence_reference_table(ps.study, c, rows);
  return r + "\n";
}

/// Where a point of a run is on the line, from the plant's aux signals (e.g. the train speed):
/// "speed_kmh = 72.0, span_position_m = 12.3", or "" when the plant has none of them.
std::string where_text(const Metrics& m, const std::vector<double>& aux) {
  std::string t;
  for (std::size_t k = 0; k < aux.size() && k < m.aux_names.size(); ++k)
    if (m.aux_names[k] == "speed_kmh" || m.aux_names[k] == "span_position_m")
      t += fmt::format(", {} = {:.1f}", m.aux_names[k], aux[k]);
  return t.empty() ? t : t.substr(2);
}

std::string largest_deviation(const Study& st, const StudyOutcome& outcome) {
  std::string r =
      "## Largest deviation\n\n| run | max abs(y − r) | at t [s] | where |\n|---|---:|---:|---|\n";
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (!st.runs[i].sweep.empty()) continue;
    const Metrics& m = outcome.runs[i].result.metrics;
    r += fmt::format("| {} | {} | {:.4f} | {} |\n", st.runs[i].name, report_number(m.max_abs_error),
                     m.t_max_abs_error_s, where_text(m, m.aux_at_max));
  }
  return r + "\n";
}

std::string error_profile(const RunConfig& rc, const Metrics& m) {
  std::string r = fmt::format("## Error profile of {} (max abs(y − r) per {} s window)\n\n",
                              rc.name, rc.settings.profile_window_s);
  r += "| window [s] | max abs(y − r) | RMS | at t [s] | where |\n|---|---:|---:|---:|---|\n";
  for (const auto& p : m.profile)
    r += fmt::format("| {:.2f}–{:.2f} | {} | {} | {:.3f} | {} |\n", p.t_start_s, p.t_end_s,
                     report_number(p.max_abs_error), report_number(p.rms_error), p.t_peak_s,
                     where_text(m, p.aux_at_peak));
  return r + "\n";
}

/// The error profile of every run that has one and writes its signals.
std::string error_profiles(const Study& st, const StudyOutcome& outcome) {
  std::string r;
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const Metrics& m = outcome.runs[i].result.metrics;
    if (m.profile.empty() || !st.runs[i].write_signals) continue;
    r += error_profile(st.runs[i], m);
  }
  return r;
}

std::string run_exceedances(const RunConfig& rc, const Metrics& m) {
  const double band = rc.settings.exceed_band;
  std::string r = fmt::format(
      "**{}**: abs(y − r) > {} during {:.3g} % of the window, in {} interval(s){}\n\n", rc.name,
      band, 100.0 * m.exceed_fraction, m.exceedances.size(),
      m.exceedances.empty()
          ? fmt::format(": the true output stays within ±{} over the whole window", band)
          : ".");
  if (m.exceedances.empty()) return r;
  r += "| from [s] | to [s] | peak abs(y − r) | at t [s] | where |\n|---:|---:|---:|---:|---|\n";
  for (const auto& e : m.exceedances)
    r += fmt::format("| {:.4f} | {:.4f} | {} | {:.4f} | {} |\n", e.t_start_s, e.t_end_s,
                     report_number(e.peak_abs_error), e.t_peak_s, where_text(m, e.aux_at_peak));
  return r + "\n";
}

/// The exceedances of every run with an exceedance band that writes its signals ("" if none).
std::string exceedances(const Study& st, const StudyOutcome& outcome) {
  std::string r;
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (!(st.runs[i].settings.exceed_band > 0) || !st.runs[i].write_signals) continue;
    r += run_exceedances(st.runs[i], outcome.runs[i].result.metrics);
  }
  return r.empty() ? r : "## Exceedances\n\n" + r;
}

/// The title of the figure (or convergence figure) whose PNG is `file`; the last match wins.
std::string figure_title(const Study& st, const std::string& file) {
  std::string title;
  for (const auto& fc : st.figures)
    if ("figures/" + fc.name + ".png" == file) title = fc.title.empty() ? fc.name : fc.title;
  for (const auto& cc : st.report.convergence)
    if (!cc.figure.empty() && "figures/" + cc.figure + ".png" == file)
      title = cc.title.empty() ? cc.figure : cc.title;
  return title;
}

std::string figures_section(const Study& st, const std::vector<std::string>& figures) {
  if (figures.empty()) return "";
  std::string r = "## Figures\n\n";
  for (const auto& f : figures) {
    const std::string title = figure_title(st, f);
    r += fmt::format("### {}\n\n![{}]({})\n\n", title, title, f);
  }
  return r;
}

}  // namespace

std::vector<ConvergenceRow> convergence_rows(const PreparedStudy& ps, const StudyOutcome& outcome,
                                             const ConvergenceConfig& c) {
  const Study& st = ps.study;
  std::map<long long, double> ref;
  if (!c.reference.empty()) {
    const auto& series = outcome.runs[run_index(st, c.reference)].series;
    if (auto it = series.find(c.signal); it != series.end())
      for (const auto& [t, v] : it->second)
        ref[std::llround(t * 1e9)] = v;  // match times to the nanosecond
  }
  std::vector<ConvergenceRow> rows;
  for (const auto& name : c.runs) {
    const std::size_t i = run_index(st, name);
    const RunOutcome& o = outcome.runs[i];
    ConvergenceRow row;
    row.run = name;
    row.stepper = st.runs[i].settings.stepper;
    row.step_s = st.runs[i].settings.step_s;
    row.ok = o.result.ok;
    row.metric = o.result.metrics.value(c.metric);
    row.max_diff = row.rms_diff = std::numeric_limits<double>::quiet_NaN();
    if (!c.reference.empty() && o.result.ok) {
      double mx = 0.0, s2 = 0.0;
      std::size_t n = 0;
      if (auto it = o.series.find(c.signal); it != o.series.end())
        for (const auto& [t, v] : it->second)
          if (auto r = ref.find(std::llround(t * 1e9)); r != ref.end()) {
            const double d = std::fabs(v - r->second);
            mx = std::max(mx, d), s2 += d * d, ++n;
          }
      row.compared = n;
      if (n > 0) row.max_diff = mx, row.rms_diff = std::sqrt(s2 / static_cast<double>(n));
    }
    rows.push_back(row);
  }
  return rows;
}

std::string make_report(const PreparedStudy& ps, const StudyOutcome& outcome,
                        const std::vector<std::string>& figures, const std::string& predictions) {
  const Study& st = ps.study;
  std::string r = header_section(st) + runs_table(ps, outcome) + run_list(st, outcome);
  for (const auto& c : st.report.convergence) r += convergence_section(ps, outcome, c);
  for (const auto& sc : st.sweeps) r += sweep_section(ps, outcome, sc);
  r += largest_deviation(st, outcome) + error_profiles(st, outcome) + exceedances(st, outcome);
  return r + predictions + figures_section(st, figures);
}

}  // namespace vsclab
