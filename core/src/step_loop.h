#pragma once
/// \file step_loop.h
/// (internal) The fixed-step loop of a run, written once for one case (Simulator::run,
/// simulator.cpp) and for W lanes (the ensemble engine, ensemble_engine.h). Step k at
/// t = t0 + k·h, for k = 0 … steps:
///
///   1. begin(k, t): the references, the plant output, the sensor and, when due, the
///      controller's sample (the new command);
///   2. first_stage(t): ẋ at (t, x) with the new command, the stepper's first stage; it also
///      evaluates the chain's signals at (t, x), which the metrics read;
///   3. account(k, t, last): the metrics of step k (and the recording); false ends the run (it
///      was cancelled, or no lane is left); `last` says k = steps, after which the run ends;
///   4. step(k, t, h): the stepper's step from t to t + h from that first stage, and the
///      divergence check; false ends the run.
///
/// The time is computed from k, not summed, so that step k of every path is at the same t.

#include <cstdint>

namespace vsclab::detail {

template <class Run>
[[gnu::always_inline]] inline void step_loop(Run& run, double t0, double h, std::int64_t steps) {
  for (std::int64_t k = 0;; ++k) {
    const double t = t0 + static_cast<double>(k) * h;
    run.begin(k, t);
    run.first_stage(t);
    const bool last = k == steps;
    if (!run.account(k, t, last) || last) break;
    if (!run.step(k, t, h)) break;
  }
}

}  // namespace vsclab::detail
