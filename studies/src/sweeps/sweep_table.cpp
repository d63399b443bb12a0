#include "vsclab/studies/sweep_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "study/metric_set.h"
#include "vsclab/studies/output_files.h"

namespace vsclab {
namespace {

using json = nlohmann::ordered_json;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

json json_num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

double quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = p * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double w = pos - static_cast<double>(lo);
  return sorted[lo] + w * (sorted[hi] - sorted[lo]);
}

std::vector<std::string> sweep_stat_metrics(const Study& st, const SweepConfig& sc) {
  std::vector<std::string> m = sc.stats.empty() ? st.report.metrics : sc.stats;
  if (m.empty()) m = {"max_abs_error", "rms_error"};
  return m;
}

namespace {

/// The statistics of one metric over the cases of base b that finished with a finite value.
MetricStats metric_stats(const PreparedStudy& ps, const StudyOutcome& outcome,
                         const SweepConfig& sc, std::size_t b, const MetricDescription& metric) {
  MetricStats s;
  s.metric = metric.name;
  s.better = metric.better;
  std::vector<double> v;
  double sum = 0.0, worst = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    if (sc.case_base[c] != b) continue;
    const RunResult& r = outcome.runs[sc.runs[c]].result;
    if (!r.ok) continue;
    const double x = r.metrics.value(metric.name);
    if (!std::isfinite(x)) continue;
    v.push_back(x);
    sum += x;
    // Strict comparisons: ties go to the first case.
    const bool worse = metric.better == Better::Lower    ? !(x <= worst)
                       : metric.better == Better::Higher ? !(x >= worst)
                                                         : false;
    if (worse) worst = x, s.worst_case = ps.study.runs[sc.runs[c]].name;
  }
  std::sort(v.begin(), v.end());
  s.n = v.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.mean = v.empty() ? nan : sum / static_cast<double>(v.size());
  s.median = quantile(v, 0.5);
  s.p5 = quantile(v, 0.05), s.p25 = quantile(v, 0.25), s.p75 = quantile(v, 0.75),
  s.p95 = quantile(v, 0.95);
  s.worst = worst;
  return s;
}

}  // namespace

std::vector<BaseStats> sweep_stats(const PreparedStudy& ps, const StudyOutcome& outcome,
                                   const SweepConfig& sc, const std::vector<std::string>& metrics) {
  const MetricSet known(ps, sc.runs);
  std::vector<BaseStats> out;
  for (std::size_t b = 0; b < sc.bases.size(); ++b) {
    BaseStats bs;
    bs.base = sc.bases[b];
    for (const auto& name : metrics)  // names validated by the loader
      bs.metrics.push_back(metric_stats(ps, outcome, sc, b, *known.find(name)));
    for (std::size_t c = 0; c < sc.runs.size(); ++c) {
      if (sc.case_base[c] != b) continue;
      ++bs.cases;
      if (!outcome.runs[sc.runs[c]].result.ok) ++bs.failures;
    }
    out.push_back(std::move(bs));
  }
  return out;
}

namespace {

/// The statistics of sweep_<name>.json: per base, per metric of sweep_stat_metrics().
json statistics_json(const PreparedStudy& ps, const StudyOutcome& outcome, const SweepConfig& sc) {
  json stats = json::array();
  for (const auto& bs : sweep_stats(ps, outcome, sc, sweep_stat_metrics(ps.study, sc))) {
    json m = json::object();
    for (const auto& s : bs.metrics)
      m[s.metric] = {{"n", s.n},
                     {"mean", json_num(s.mean)},
                     {"median", json_num(s.median)},
                     {"p5", json_num(s.p5)},
                     {"p25", json_num(s.p25)},
                     {"p75", json_num(s.p75)},
                     {"p95", json_num(s.p95)},
                     {"worst", json_num(s.worst)},
                     {"worst_case", s.worst_case.empty() ? json(nullptr) : json(s.worst_case)},
                     {"better", to_string(s.better)}};
    stats.push_back(
        {{"base", bs.base}, {"cases", bs.cases}, {"failures", bs.failures}, {"metrics", m}});
  }
  return stats;
}

/// The random keys of sweep_<name>.json, with the bounds of a truncated normal.
json random_json(const SweepConfig& sc) {
  json random = json::array();
  for (const auto& p : sc.random) {
    random.push_back({{"key", p.key},
                      {"distribution", p.dist},
                      {"group", p.group.empty() ? p.key : p.group},
                      {"a", p.a},
                      {"b", p.b}});
    if (p.truncated())
      random.back()["min"] = json_num(p.min), random.back()["max"] = json_num(p.max);
  }
  return random;
}

}  // namespace

std::vector<std::string> write_sweep_tables(const PreparedStudy& ps, const StudyOutcome& outcome,
                                            const SweepConfig& sc,
                                            const std::filesystem::path& out) {
  const Study& st = ps.study;
  const std::string csv_name = "sweep_" + sc.name + ".csv",
                    json_name = "sweep_" + sc.name + ".json";
  const MetricSet known(ps, sc.runs);
  const std::vector<MetricDescription>& columns = known.metrics();
  std::string csv = "case,base,draw";
  for (const auto& k : sc.keys) csv.append(",").append(csv_field(k));
  csv += ",status";
  for (const auto& m : columns) csv += fmt::format(",{}", m.name);
  csv += ",reason\n";
  json cases = json::array();
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const std::size_t i = sc.runs[c];
    const RunResult& r = outcome.runs[i].result;
    csv += fmt::format("{},{},{}", st.runs[i].name, sc.bases[sc.case_base[c]], sc.case_draw[c]);
    json values = json::object();
    for (std::size_t k = 0; k < sc.keys.size(); ++k) {
      csv.append(",").append(csv_field(sc.values[c][k]));
      values[sc.keys[k]] = sc.values[c][k];
    }
    csv += r.ok ? ",ok" : ",failed";
    json metrics = json::object();
    for (const auto& m : columns) {
      const std::optional<double> v = reported_value(r.metrics, m.name);
      csv.append(",").append(v ? csv_num(*v) : std::string());
      metrics[m.name] = v ? json_num(*v) : json(nullptr);
    }
    csv.append(",").append(csv_field(r.reason)).append("\n");
    cases.push_back({{"case", st.runs[i].name},
                     {"base", sc.bases[sc.case_base[c]]},
                     {"draw", sc.case_draw[c]},
                     {"values", values},
                     {"status", r.ok ? "ok" : "failed"},
                     {"reason", r.ok ? json(nullptr) : json(r.reason)},
                     {"metrics", metrics}});
  }
  const json j = {{"sweep", sc.name},
                  {"study", st.name},
                  {"seed", sc.seed},
                  {"bases", sc.bases},
                  {"keys", sc.keys},
                  {"grid_keys", sc.grid_keys},
                  {"draws", sc.draws},
                  {"common_random_numbers", sc.common_random_numbers},
                  {"random", random_json(sc)},
                  {"statistics", statistics_json(ps, outcome, sc)},
                  {"cases", cases}};
  write_file_atomic(out / csv_name, csv);
  write_file_atomic(out / json_name, j.dump(1) + "\n");
  return {csv_name, json_name};
}

}  // namespace vsclab
