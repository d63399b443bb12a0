#include "tune/tune_objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "vsclab/studies/sweep_table.h"

namespace vsclab {

double scenario_statistic(std::vector<double> v, const ScenarioStatistic& s) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::string& st = s.statistic;
  if (st == "mean") return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  if (st == "median") return quantile(v, 0.5);
  if (st == "max") return v.back();
  if (st == "min") return v.front();
  if (st == "cvar") {
    // The mean of the worst ceil((1 − level)·n) values (at least one): the tail beyond the
    // level-quantile, on a finite sample.
    const double tail = std::ceil((1.0 - s.level) * static_cast<double>(v.size()) - 1e-9);
    const auto k = std::max<std::size_t>(1, static_cast<std::size_t>(tail));
    return std::accumulate(v.end() - static_cast<std::ptrdiff_t>(k), v.end(), 0.0) /
           static_cast<double>(k);
  }
  return quantile(v, s.level);  // pNN
}

Evaluation evaluate_scenarios(const TuneConfig& tc, const std::vector<const RunResult*>& runs) {
  Evaluation e;
  e.scenarios = runs.size();
  auto values = [&](const std::string& metric) {
    std::vector<double> v;
    for (const RunResult* r : runs)
      if (r->ok) v.push_back(r->metrics.value(metric));
    return v;
  };
  for (const RunResult* r : runs) e.failures += r->ok ? 0 : 1;
  for (const auto& t : tc.objective) {
    e.terms.push_back(scenario_statistic(values(t.metric), t));
    e.objective += t.weight * e.terms.back();
  }
  e.violation = static_cast<double>(e.failures);
  for (const auto& c : tc.constraints) {
    e.constraints.push_back(scenario_statistic(values(c.metric), c));
    // A constraint that cannot be computed (every scenario failed, or NaN) counts as violated.
    e.violation +=
        std::isnan(e.constraints.back()) ? 1.0 : std::max(0.0, e.constraints.back() - c.bound);
  }
  const std::vector<double> first = values(tc.objective.front().metric);
  ScenarioStatistic summary;
  summary.statistic = "median";
  e.median = scenario_statistic(first, summary);
  summary.statistic = "p95";
  summary.level = 0.95;
  e.p95 = scenario_statistic(first, summary);
  summary.statistic = "max";
  e.worst = scenario_statistic(first, summary);
  const std::vector<double> tv = values("command_tv_per_s"), hz = values("chatter_frequency_hz");
  e.command_tv_worst = scenario_statistic(tv, summary);
  summary.statistic = "median";
  e.command_tv_median = scenario_statistic(tv, summary);
  e.chatter_hz_median = scenario_statistic(hz, summary);  // NaN values (no line) left out
  e.chattering = static_cast<std::size_t>(
      std::count_if(hz.begin(), hz.end(), [](double x) { return !std::isnan(x); }));
  for (const Specification& spec : tc.specifications)
    e.specifications.push_back(tally_spec(spec, runs));
  if (std::isnan(e.objective) && e.violation == 0.0) e.violation = 1.0;
  const double pen = tc.penalty * e.violation;
  auto finite = [](double x) { return std::isnan(x) ? 0.0 : x; };
  if (tc.pareto())
    for (const double t : e.terms) e.fitness.push_back(finite(t) + pen);
  else
    e.fitness.push_back(finite(e.objective) + pen);
  return e;
}

}  // namespace vsclab
