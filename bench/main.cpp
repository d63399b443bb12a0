// vsclab_bench: the per-step cost of every loop of the studies, the abstraction cost of the
// framework against a hand-fused Test 2 loop, allocations per step, and the cost of the pieces.
// docs/benchmarks.md lists every case and counter.
//   build/bench/vsclab_bench --benchmark_format=json --benchmark_out=results/bench.json
//   build/bench/vsclab_bench --benchmark_filter='^(fused|framework|ratio)/'
//       --benchmark_repetitions=10 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "cases.h"
#include "summary.h"

int main(int argc, char** argv) {
  // The summary wraps the display reporter, so the display flags are read here, before
  // Initialize() consumes them.
  std::string format = "console", color = "auto";
  bool tabular = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a.starts_with("--benchmark_format=")) format = a.substr(a.find('=') + 1);
    if (a.starts_with("--benchmark_color=")) color = a.substr(a.find('=') + 1);
    if (a == "--benchmark_counters_tabular" || a == "--benchmark_counters_tabular=true")
      tabular = true;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    vsclab::bench::register_abstraction_cases();
    vsclab::bench::register_ensemble_cases();
    vsclab::bench::register_loop_cases();
    vsclab::bench::register_piece_cases();
  } catch (const std::exception& e) {
    std::cerr << "vsclab_bench: " << e.what() << "\n";
    return 1;
  }
  const bool use_color =
      color == "true" || color == "yes" || (color == "auto" && ::isatty(STDOUT_FILENO));
  vsclab::bench::SummaryReporter reporter(
      vsclab::bench::make_display_reporter(format, use_color, tabular), std::cerr);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  vsclab::bench::remove_temp_files();
  return 0;
}
