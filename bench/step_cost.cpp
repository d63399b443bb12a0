// Per-step cost and per-step allocations of every closed loop the studies use: one case per
// distinct combination plant / actuator / filters / controller (loops.h) and stepper, registered
// at run time.
//   loop/<plant>/<actuator>/<filters>/<controller>/<stepper>     time_per_step, steps_per_s
//   allocs/<plant>/<actuator>/<filters>/<controller>/<stepper>   allocs_per_step, loop_allocs, ...
// Every case runs the representative run's own settings (length, step, metrics) with the
// stepper replaced, and no sink.

#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.h"
#include "cases.h"
#include "loops.h"

namespace vsclab::bench {
namespace {

struct LoopCase {
  const LoopCombination* loop;
  std::string stepper;
  Simulator sim;
};

std::vector<std::unique_ptr<LoopCase>>& loop_cases() {
  static std::vector<std::unique_ptr<LoopCase>> cases;
  return cases;
}

void run_loop(benchmark::State& state, const LoopCase* c) {
  std::int64_t steps = 0;
  RunResult r;
  for (auto _ : state) {
    r = c->sim.run(nullptr);
    benchmark::DoNotOptimize(r.metrics.max_abs_error);
    steps += r.steps;
  }
  set_step_counters(state, static_cast<double>(steps));
  std::string label = c->loop->study + ":" + c->loop->run->name;
  if (!r.ok) label += " (stopped: " + r.reason + ")";
  state.SetLabel(label);
}

/// allocs_per_step = (allocs(2N) − allocs(N)) / N for whole runs of N and 2N steps (setup and
/// finish cancel, what remains grows with the run); the same with the metrics that keep
/// per-window records switched off (profile_window_s = exceed_band = 0); and loop_allocs, the
/// allocations between the second and the last step of a 2N-step run.
void count_allocations(benchmark::State& state, const LoopCase* c) {
  const std::int64_t n = std::max<std::int64_t>(c->sim.num_steps() / 2, 1000);
  auto sim_with = [&](std::int64_t steps, bool window_records, std::int64_t decimation) {
    return make_simulator(*c->loop->run, [&](RunSettings& s) {
      s.stepper = c->stepper;
      set_steps(s, steps);
      s.decimation = decimation;
      if (!window_records) s.profile_window_s = 0.0, s.exceed_band = 0.0;
    });
  };
  const Simulator half = sim_with(n, true, 1), full = sim_with(2 * n, true, 1);
  const Simulator half_off = sim_with(n, false, 1), full_off = sim_with(2 * n, false, 1);
  std::uint64_t a_n = 0, a_2n = 0, b_n = 0, b_2n = 0;
  AllocationProbe probe;
  bool ok = true;
  for (auto _ : state) {
    RunResult r1, r2, r3, r4;
    a_n = allocations_during([&] { r1 = half.run(nullptr); });
    a_2n = allocations_during([&] { r2 = full.run(nullptr); });
    b_n = allocations_during([&] { r3 = half_off.run(nullptr); });
    b_2n = allocations_during([&] { r4 = full_off.run(nullptr); });
    full.run(&probe);
    ok = r1.ok && r2.ok && r3.ok && r4.ok;
  }
  const double dn = static_cast<double>(n);
  state.counters["allocs_per_step"] = (static_cast<double>(a_2n) - static_cast<double>(a_n)) / dn;
  state.counters["allocs_per_step_no_window_records"] =
      (static_cast<double>(b_2n) - static_cast<double>(b_n)) / dn;
  state.counters["allocs_run_N"] = static_cast<double>(a_n);
  state.counters["allocs_run_2N"] = static_cast<double>(a_2n);
  state.counters["loop_allocs"] = static_cast<double>(probe.loop_allocations());
  state.counters["loop_allocs_per_step"] =
      static_cast<double>(probe.loop_allocations()) /
      static_cast<double>(std::max<std::int64_t>(probe.rows() - 2, 1));
  state.counters["N"] = dn;
  std::string label = c->loop->study + ":" + c->loop->run->name;
  if (!ok) label += " (a run stopped early: counts cover fewer steps)";
  state.SetLabel(label);
}

}  // namespace

void register_loop_cases() {
  for (const LoopCombination& loop : distinct_loops())
    for (const std::string& stepper : stepper_names())
      loop_cases().push_back(std::make_unique<LoopCase>(
          LoopCase{&loop, stepper,
                   make_simulator(*loop.run, [&](RunSettings& s) { s.stepper = stepper; })}));
  for (const auto& c : loop_cases())
    benchmark::RegisterBenchmark(("loop/" + c->loop->key + "/" + c->stepper).c_str(), run_loop,
                                 c.get())
        ->Unit(benchmark::kMillisecond);
  for (const auto& c : loop_cases())
    benchmark::RegisterBenchmark(("allocs/" + c->loop->key + "/" + c->stepper).c_str(),
                                 count_allocations, c.get())
        ->Iterations(1)
        ->Repetitions(1)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace vsclab::bench
