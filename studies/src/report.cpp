#include "vsclab/studies/report.h"

#include "vsclab/studies/sweep_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace vsclab {
namespace {

std::string num(double v) {
  if (std::isnan(v)) return "—";
  return fmt::format("{:.4g}", v);
}

std::string escape(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

/// Sweeps with more cases than this list them in their table file only.
constexpr std::size_t kMaxCaseRows = 200;

std::size_t run_index(const Study& st, const std::string& name) {
  for (std::size_t i = 0; i < st.runs.size(); ++i)
    if (st.runs[i].name == name) return i;
  return st.runs.size();
}

}  // namespace

std::vector<ConvergenceRow> convergence_rows(const PreparedStudy& ps, const StudyOutcome& outcome,
                                             const ConvergenceConfig& c) {
  const Study& st = ps.study;
  std::map<long long, double> ref;
  if (!c.reference.empty()) {
    const auto& series = outcome.runs[run_index(st, c.reference)].series;
    if (auto it = series.find(c.signal); it != series.end())
      for (const auto& [t, v] : it->second) ref[std::llround(t * 1e9)] = v;  // match times to the nanosecond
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
    row.metric = o.result.metrics.*(find_metric(c.metric)->member);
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

std::string make_report(const PreparedStudy& ps, const StudyOutcome& outcome, const std::vector<std::string>& figures) {
  const Study& st = ps.study;
  std::string r;
  r += fmt::format("# {}\n\n", st.report.title.empty() ? "Study " + st.name : st.report.title);
  if (!st.description.empty()) r += st.description + "\n\n";
  r += fmt::format("Produced by `vsclab run {}` (study `{}`). Metrics are evaluated on the true plant output "
                   "over each run's evaluation window; units: [y] is the unit of the controlled output "
                   "(N for the pantograph's contact force), see docs/metrics.md.\n\n",
                   st.source.generic_string(), st.name);

  r += "## Runs\n\n| run | status |";
  for (const auto& m : st.report.metrics) r += fmt::format(" {} {} |", m, find_metric(m)->unit);
  r += " paper |\n|---|---|";
  for (std::size_t i = 0; i < st.report.metrics.size(); ++i) r += "---:|";
  r += "---|\n";
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (!st.runs[i].sweep.empty()) continue;
    const RunResult& res = outcome.runs[i].result;
    r += fmt::format("| {} | {} |", st.runs[i].name, res.ok ? "ok" : "failed");
    for (const auto& m : st.report.metrics) {
      const double v = res.metrics.*(find_metric(m)->member);
      r += " " + (std::string(find_metric(m)->unit) == "1" && std::string(m).find("fraction") != std::string::npos
                      ? (std::isnan(v) ? "—" : fmt::format("{:.3g} %", 100.0 * v))
                      : num(v)) + " |";
    }
    r += fmt::format(" {} |\n", escape(st.runs[i].paper));
  }
  r += "\n";
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const auto& rc = st.runs[i];
    if (!rc.sweep.empty()) continue;
    r += fmt::format("- **{}**: {}", rc.name, rc.description.empty() ? "(no description)" : rc.description);
    r += fmt::format(" — h = {} s, {}, window t ≥ {} s", rc.settings.step_s, rc.settings.stepper, rc.settings.t_eval_start_s);
    if (!outcome.runs[i].result.ok) r += fmt::format(". **Failed**: {}", outcome.runs[i].result.reason);
    r += "\n";
  }
  r += "\n";

  for (const auto& c : st.report.convergence) {
    r += fmt::format("## {}\n\n", c.title.empty() ? "Convergence of " + c.metric : c.title);
    const auto rows = convergence_rows(ps, outcome, c);
    auto order = [](double a, double b, double ha, double hb) { return num(std::log(a / b) / std::log(ha / hb)); };
    if (c.reference.empty()) {
      r += fmt::format("| run | step h [s] | {} | ratio to previous | observed order log(ratio)/log(h ratio) |\n", c.metric);
      r += "|---|---:|---:|---:|---:|\n";
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& w = rows[k];
        if (k == 0) r += fmt::format("| {} | {} | {} | | |\n", w.run, w.step_s, num(w.metric));
        else
          r += fmt::format("| {} | {} | {} | {} | {} |\n", w.run, w.step_s, num(w.metric), num(rows[k - 1].metric / w.metric),
                           order(rows[k - 1].metric, w.metric, rows[k - 1].step_s, w.step_s));
      }
    } else {
      r += fmt::format("Reference: run `{}` (h = {} s); `{}` compared at the times both record.\n\n", c.reference,
                       st.runs[run_index(st, c.reference)].settings.step_s, c.signal);
      r += fmt::format("| run | stepper | step h [s] | max abs(Δ{}) | RMS Δ{} | order (max) | {} | order ({}) |\n", c.signal,
                       c.signal, c.metric, c.metric);
      r += "|---|---|---:|---:|---:|---:|---:|---:|\n";
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto& w = rows[k];
        const bool prev = k > 0 && rows[k - 1].ok && w.ok;
        r += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", w.run, w.stepper, w.step_s,
                         w.ok ? num(w.max_diff) : "failed", num(w.rms_diff),
                         prev ? order(rows[k - 1].max_diff, w.max_diff, rows[k - 1].step_s, w.step_s) : "",
                         num(w.metric), prev ? order(rows[k - 1].metric, w.metric, rows[k - 1].step_s, w.step_s) : "");
      }
    }
    r += "\n";
  }

  for (const auto& sc : st.sweeps) {
    const std::string best = best_case(ps, outcome, sc);
    std::string bases;
    for (const auto& b : sc.bases) bases += (bases.empty() ? "" : ", ") + b;
    std::size_t grid_points = sc.bases.empty() ? 0 : sc.runs.size() / sc.bases.size();
    if (sc.draws > 0) grid_points /= static_cast<std::size_t>(sc.draws);
    r += fmt::format("## Sweep {} ({} {}, {} cases", sc.name, sc.bases.size() > 1 ? "base runs" : "base run", bases, sc.runs.size());
    if (sc.bases.size() > 1 || sc.draws > 0) {
      r += fmt::format(" = {} base{} × {} grid point{}", sc.bases.size(), sc.bases.size() > 1 ? "s" : "", grid_points,
                       grid_points > 1 ? "s" : "");
      if (sc.draws > 0) r += fmt::format(" × {} random draws", sc.draws);
    }
    r += ")\n\n";
    if (sc.bases.size() > 1 || sc.draws > 0)
      for (std::size_t k = 0; k < sc.grid_keys; ++k) {
        std::vector<std::string> seen;
        for (const auto& row : sc.values)
          if (std::find(seen.begin(), seen.end(), row[k]) == seen.end()) seen.push_back(row[k]);
        std::string list;
        for (const auto& v : seen) list += (list.empty() ? "" : ", ") + escape(v);
        r += fmt::format("Grid: `{}` = {}.\n\n", sc.keys[k], list);
      }
    if (!sc.random.empty()) {
      r += fmt::format("Random keys (study seed {}, {}):\n\n", st.seed,
                       sc.common_random_numbers ? "common random numbers: draw d is the same for every base and grid point"
                                                : "an independent stream per case");
      for (const auto& p : sc.random) {
        std::string d;
        if (p.dist == "uniform_rel") d = fmt::format("uniform, ±{} % of the base run's value", 100.0 * p.a);
        else if (p.dist == "normal_rel") d = fmt::format("normal, standard deviation {} % of the base run's value", 100.0 * p.a);
        else if (p.dist == "normal") d = fmt::format("normal, mean {}, standard deviation {}", p.a, p.b);
        else if (p.dist == "uniform") d = fmt::format("uniform on [{}, {}]", p.a, p.b);
        else d = fmt::format("integers {} … {}", p.a, p.b);
        r += fmt::format("- `{}`: {}{}\n", p.key, d, p.group.empty() ? "" : fmt::format(" (group `{}`)", p.group));
      }
      r += "\n";
    }
    r += fmt::format("Every case: `sweep_{}.csv` and `sweep_{}.json`.\n\n", sc.name, sc.name);
    if (sc.bases.size() > 1 || sc.draws > 0) {
      const auto metrics = sweep_stat_metrics(st, sc);
      r += "Statistics over the cases that finished (p5, p95: 5th and 95th percentiles; worst: the largest value):\n\n";
      r += "| base | metric | cases | failed | mean | median | p5 | p95 | worst | worst case |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
      for (const auto& bs : sweep_stats(ps, outcome, sc, metrics))
        for (const auto& m : bs.metrics)
          r += fmt::format("| {} | {} {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", bs.base, m.metric, find_metric(m.metric)->unit,
                           bs.cases, bs.failures, num(m.mean), num(m.median), num(m.p5), num(m.p95), num(m.worst),
                           m.worst_case.empty() ? "—" : m.worst_case);
      r += "\n";
    }
    if (!sc.select.empty())
      r += best.empty() ? fmt::format("No case finished; nothing selected by {}.\n\n", sc.select)
                        : fmt::format("Selected by the smallest {}: **{}**.\n\n", sc.select, best);
    if (sc.runs.size() > kMaxCaseRows) {
      r += fmt::format("({} cases: the table of every case is in `sweep_{}.csv`.)\n\n", sc.runs.size(), sc.name);
      continue;
    }
    r += "| case |";
    if (sc.bases.size() > 1) r += " base |";
    if (sc.draws > 0) r += " draw |";
    for (const auto& k : sc.keys) r += fmt::format(" {} |", k);
    std::vector<std::string> cols = st.report.metrics;
    if (!sc.select.empty() && std::find(cols.begin(), cols.end(), sc.select) == cols.end()) cols.insert(cols.begin(), sc.select);
    for (const auto& m : cols) r += fmt::format(" {} |", m);
    r += " status |\n|---|";
    for (std::size_t k = 0; k < sc.keys.size() + cols.size() + (sc.bases.size() > 1) + (sc.draws > 0); ++k) r += "---:|";
    r += "---|\n";
    for (std::size_t c = 0; c < sc.runs.size(); ++c) {
      const std::size_t i = sc.runs[c];
      const RunResult& res = outcome.runs[i].result;
      const bool is_best = st.runs[i].name == best;
      r += fmt::format("| {} |", is_best ? "**" + st.runs[i].name + "**" : st.runs[i].name);
      if (sc.bases.size() > 1) r += fmt::format(" {} |", sc.bases[sc.case_base[c]]);
      if (sc.draws > 0) r += fmt::format(" {} |", sc.case_draw[c]);
      for (const auto& v : sc.values[c]) r += fmt::format(" {} |", escape(v));
      for (const auto& m : cols) r += " " + num(res.metrics.*(find_metric(m)->member)) + " |";
      r += fmt::format(" {} |\n", res.ok ? "ok" : "failed");
    }
    r += "\n";
  }

  // Where the largest deviation happened, with the plant's aux signals (e.g. the train speed).
  auto aux_text = [](const Metrics& m, const std::vector<double>& v) {
    std::string t;
    for (std::size_t k = 0; k < v.size() && k < m.aux_names.size(); ++k)
      if (m.aux_names[k] == "speed_kmh" || m.aux_names[k] == "span_position_m")
        t += fmt::format(", {} = {:.1f}", m.aux_names[k], v[k]);
    return t;
  };
  r += "## Largest deviation\n\n| run | max abs(y − r) | at t [s] | where |\n|---|---:|---:|---|\n";
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (!st.runs[i].sweep.empty()) continue;
    const Metrics& m = outcome.runs[i].result.metrics;
    const std::string where = aux_text(m, m.aux_at_max);
    r += fmt::format("| {} | {} | {:.4f} | {} |\n", st.runs[i].name, num(m.max_abs_error), m.t_max_abs_error_s,
                     where.empty() ? "" : where.substr(2));
  }
  r += "\n";

  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const Metrics& m = outcome.runs[i].result.metrics;
    if (m.profile.empty() || !st.runs[i].write_signals) continue;
    r += fmt::format("## Error profile of {} (max abs(y − r) per {} s window)\n\n", st.runs[i].name,
                     st.runs[i].settings.profile_window_s);
    r += "| window [s] | max abs(y − r) | RMS | at t [s] | where |\n|---|---:|---:|---:|---|\n";
    for (const auto& p : m.profile) {
      const std::string where = aux_text(m, p.aux_at_peak);
      r += fmt::format("| {:.2f}–{:.2f} | {} | {} | {:.3f} | {} |\n", p.t_start_s, p.t_end_s, num(p.max_abs_error),
                       num(p.rms_error), p.t_peak_s, where.empty() ? "" : where.substr(2));
    }
    r += "\n";
  }

  bool any_ex = false;
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (!(st.runs[i].settings.exceed_band > 0) || !st.runs[i].write_signals) continue;
    if (!any_ex) r += "## Exceedances\n\n", any_ex = true;
    const Metrics& m = outcome.runs[i].result.metrics;
    r += fmt::format("**{}**: abs(y − r) > {} during {:.3g} % of the window, in {} interval(s){}\n\n", st.runs[i].name,
                     st.runs[i].settings.exceed_band, 100.0 * m.exceed_fraction, m.exceedances.size(),
                     m.exceedances.empty() ? fmt::format(": the true output stays within ±{} over the whole window",
                                                         st.runs[i].settings.exceed_band)
                                           : ".");
    if (m.exceedances.empty()) continue;
    r += "| from [s] | to [s] | peak abs(y − r) | at t [s] | where |\n|---:|---:|---:|---:|---|\n";
    for (const auto& e : m.exceedances) {
      const std::string where = aux_text(m, e.aux_at_peak);
      r += fmt::format("| {:.4f} | {:.4f} | {} | {:.4f} | {} |\n", e.t_start_s, e.t_end_s, num(e.peak_abs_error), e.t_peak_s,
                       where.empty() ? "" : where.substr(2));
    }
    r += "\n";
  }

  if (!figures.empty()) {
    r += "## Figures\n\n";
    for (const auto& f : figures) {
      std::string title;
      for (const auto& fc : st.figures)
        if ("figures/" + fc.name + ".png" == f) title = fc.title.empty() ? fc.name : fc.title;
      for (const auto& cc : st.report.convergence)
        if (!cc.figure.empty() && "figures/" + cc.figure + ".png" == f) title = cc.title.empty() ? cc.figure : cc.title;
      r += fmt::format("### {}\n\n![{}]({})\n\n", title, title, f);
    }
  }
  return r;
}

}  // namespace vsclab
