#pragma once
/// \file cases.h
/// The counters every benchmark of this binary reports, and the registration functions of its
/// source files (called from main.cpp, so nothing relies on static registration objects).

#include <benchmark/benchmark.h>

#include <cstdint>

namespace vsclab::bench {

/// time_per_step: seconds per integration step (the console shows it with an SI prefix, e.g.
/// "255.019ns"; the JSON holds seconds); steps_per_s: its inverse. `steps` is the total over all
/// iterations of the case.
inline void set_step_counters(benchmark::State& state, double steps) {
  state.counters["time_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
}

/// loop/… and allocs/…: per-step cost and allocations of every loop of the studies (step_cost.cpp).
void register_loop_cases();
/// fused/test2, framework/test2, ratio/test2: the abstraction cost (abstraction_cost.cpp).
void register_abstraction_cases();
/// piece/…, recorder/…, scaling/…, study/…: the pieces, the recorder, h-scaling, the paper study
/// (pieces.cpp).
void register_piece_cases();
/// ensemble/…, ratio_ensemble/…, allocs_ensemble/…: ensemble stepping (ensemble_cost.cpp).
void register_ensemble_cases();
/// Removes the temporary CSV files of the recorder cases.
void remove_temp_files();

}  // namespace vsclab::bench
