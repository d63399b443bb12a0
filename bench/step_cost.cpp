// Per-step cost of the closed loops of the paper study (studies/paper.toml), one benchmark case
// per run, registered at run time. Reports the time per integration step and steps per second.
//   build/bench/vsclab_bench --benchmark_format=json --benchmark_out=bench.json

#include <benchmark/benchmark.h>

#include <filesystem>

#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace {

void run_loop(benchmark::State& state, const vsclab::Simulator* sim) {
  std::int64_t steps = 0;
  for (auto _ : state) {
    const vsclab::RunResult r = sim->run(nullptr);
    benchmark::DoNotOptimize(r.metrics.max_abs_error);
    steps += r.steps;
  }
  // Seconds per integration step (shown with an SI prefix, e.g. "330n"); JSON holds seconds.
  state.counters["time_per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static const vsclab::PreparedStudy study =
      vsclab::load_study(std::filesystem::path(VSCLAB_SOURCE_DIR) / "studies" / "paper.toml", vsclab::builtin_catalog());
  for (std::size_t i = 0; i < study.study.runs.size(); ++i)
    benchmark::RegisterBenchmark(("paper/" + study.study.runs[i].name).c_str(), run_loop, &study.simulators[i])
        ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
