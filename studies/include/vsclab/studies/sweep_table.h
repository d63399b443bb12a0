#pragma once
/// \file sweep_table.h
/// The results of a sweep as tables, and their statistics per base run (e.g. per controller):
///   sweep_<name>.csv    one row per case: case, base, draw, every key's value, status, every
///                       metric of the sweep's runs (the generic ones, then those their plants
///                       declare, in first-seen order; empty for a case without it), reason
///   sweep_<name>.json   the same rows (null for a metric a case does not have), and the
///                       statistics
/// Statistics are over the cases that finished (status ok) and whose value is finite:
/// mean, median, 5th and 95th percentiles (linear interpolation between order statistics,
/// numpy's default), and the worst case with its value: the largest value of a metric where
/// lower is better, the smallest where higher is better, none (NaN) where neither is.

#include <filesystem>
#include <string>
#include <vector>

#include "vsclab/studies/outcome.h"

namespace vsclab {

struct MetricStats {
  std::string metric;
  Better better = Better::Lower;  ///< which way the metric improves (decides the worst case)
  std::size_t n = 0;              ///< finite values among the ok cases
  double mean = 0.0, median = 0.0, p5 = 0.0, p25 = 0.0, p75 = 0.0, p95 = 0.0, worst = 0.0;
  std::string worst_case;  ///< "" when no case has a finite value or better is Neither
};

struct BaseStats {
  std::string base;
  std::size_t cases = 0, failures = 0;
  std::vector<MetricStats> metrics;  ///< in the order of sweep_stat_metrics()
};

/// The p-quantile (0 ≤ p ≤ 1) of sorted values, interpolated linearly (NaN if empty).
double quantile(const std::vector<double>& sorted, double p);

/// The metrics a sweep summarises: its `stats`, or else the report's metrics.
std::vector<std::string> sweep_stat_metrics(const Study& study, const SweepConfig& sweep);

/// Statistics of `metrics` per base run, over the cases of the sweep.
std::vector<BaseStats> sweep_stats(const PreparedStudy& study, const StudyOutcome& outcome,
                                   const SweepConfig& sweep,
                                   const std::vector<std::string>& metrics);

/// Writes sweep_<name>.csv and sweep_<name>.json (atomically); returns their names.
std::vector<std::string> write_sweep_tables(const PreparedStudy& study, const StudyOutcome& outcome,
                                            const SweepConfig& sweep,
                                            const std::filesystem::path& out);

}  // namespace vsclab
