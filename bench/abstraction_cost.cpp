// The abstraction cost: the framework's Test 2 loop against the hand-fused one (fused_test2.h),
// measured in the same binary and the same run.
//   fused/test2       the fused loop, final state only              time_per_step
//   framework/test2   Simulator::run(nullptr) of paper.toml's test2  time_per_step
//   ratio/test2       both, alternating within every iteration:      ratio = framework / fused
//                     (the case's own time is the framework's; less exposed to drifting load)
//   ratio_metrics/test2  the same against the fused loop that also computes the framework's
//                     metrics (fused_test2_metrics): ratio = framework / fused-with-metrics
// The ratio of the medians of fused/test2 and framework/test2 over --benchmark_repetitions is
// printed at the end of the run (summary.h).

#include <chrono>

#include "cases.h"
#include "fused_test2.h"
#include "loops.h"

namespace vsclab::bench {
namespace {

const Simulator& test2() { return paper_simulator("test2"); }

const FusedTest2Config& fused_test2_config() {
  static const FusedTest2Config c = fused_config(test2());
  return c;
}

void fused(benchmark::State& state) {
  const FusedTest2Config& c = fused_test2_config();
  std::int64_t steps = 0;
  for (auto _ : state) {
    const FusedFinal f = fused_test2_final(c);
    benchmark::DoNotOptimize(f.force_N);
    steps += f.steps;
  }
  set_step_counters(state, static_cast<double>(steps));
}

void framework(benchmark::State& state) {
  const Simulator& sim = test2();
  std::int64_t steps = 0;
  for (auto _ : state) {
    const RunResult r = sim.run(nullptr);
    benchmark::DoNotOptimize(r.metrics.max_abs_error);
    steps += r.steps;
  }
  set_step_counters(state, static_cast<double>(steps));
}

/// Alternates `fused_loop` and the framework's run within every iteration; the case's own time
/// is the framework's, the counters give both per step and their ratio.
template <class Fused>
void alternate(benchmark::State& state, Fused&& fused_loop) {
  using Clock = std::chrono::steady_clock;
  const Simulator& sim = test2();
  double t_fused = 0.0, t_framework = 0.0;
  std::int64_t steps = 0;
  for (auto _ : state) {
    const auto a = Clock::now();
    fused_loop();
    const auto b = Clock::now();
    const RunResult r = sim.run(nullptr);
    benchmark::DoNotOptimize(r.metrics.max_abs_error);
    const auto e = Clock::now();
    const double tf = std::chrono::duration<double>(b - a).count();
    const double tw = std::chrono::duration<double>(e - b).count();
    t_fused += tf, t_framework += tw;
    steps += r.steps;
    state.SetIterationTime(tw);
  }
  const double n = static_cast<double>(steps);
  state.counters["fused_time_per_step"] = t_fused / n;
  state.counters["framework_time_per_step"] = t_framework / n;
  state.counters["ratio"] = t_framework / t_fused;
}

void ratio(benchmark::State& state) {
  const FusedTest2Config& c = fused_test2_config();
  alternate(state, [&] { benchmark::DoNotOptimize(fused_test2_final(c).force_N); });
}

void ratio_metrics(benchmark::State& state) {
  const FusedTest2Config& c = fused_test2_config();
  alternate(state, [&] { benchmark::DoNotOptimize(fused_test2_metrics(c).max_abs_error); });
}

}  // namespace

void register_abstraction_cases() {
  benchmark::RegisterBenchmark("fused/test2", fused)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("framework/test2", framework)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ratio/test2", ratio)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("ratio_metrics/test2", ratio_metrics)
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
}

}  // namespace vsclab::bench
