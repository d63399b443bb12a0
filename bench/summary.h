#pragma once
/// \file summary.h
/// A display reporter that forwards every result to the usual one (console, JSON or CSV) and,
/// at the end, prints the derived figures the issue asks for to a separate stream (stderr):
/// the ratio framework/test2 ÷ fused/test2 of the median time per step, the interleaved
/// ratio/test2, allocations per step of every loop, the recorder's cost per row, time per
/// simulated second × h for the step ladder, and the paper study's wall time. Medians come
/// from the "median" aggregates when --benchmark_repetitions > 1, otherwise from the runs.

#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace vsclab::bench {

class SummaryReporter final : public benchmark::BenchmarkReporter {
 public:
  SummaryReporter(std::unique_ptr<benchmark::BenchmarkReporter> display, std::ostream& summary);
  bool ReportContext(const Context& context) override;
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

 private:
  struct Case {
    std::vector<std::map<std::string, double>> runs;  ///< counters of each repetition
    std::map<std::string, double> median;             ///< the "median" aggregate, if reported
  };
  /// The median of counter `name` of case `bench` (NaN if absent).
  double median(const std::string& bench, const std::string& name) const;
  // The summary's sections, in Finalize()'s order.
  void write_abstraction_cost();
  void write_allocations();
  void write_recorders();
  void write_scaling();
  std::unique_ptr<benchmark::BenchmarkReporter> display_;
  std::ostream& out_;
  std::map<std::string, Case> cases_;
  std::vector<std::string> order_;
};

/// The display reporter for --benchmark_format (console | json | csv), as the library makes it.
std::unique_ptr<benchmark::BenchmarkReporter> make_display_reporter(const std::string& format,
                                                                    bool color, bool tabular);

}  // namespace vsclab::bench
