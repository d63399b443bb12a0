#pragma once
/// \file lane_gains.h
/// (internal) The laws' scheduled parameters on the lanes at a sample (EnsembleSetup::schedules):
/// what Simulator::Impl::controller_inputs computes for one case, for W lanes. Included by
/// ensemble_engine.h, after lane_batch.h.

#include <algorithm>
#include <array>
#include <cstddef>

#include "ensemble_setup.h"
#include "schedule_value.h"
#include "vsclab/core/gain_schedule.h"

namespace vsclab::detail {

/// The schedulable parameters of the W lanes at t into `gains` (a lane array of s.n_gains
/// values): each lane's own values (s.gains0), then each schedule's value at its signal in the
/// scalar run's order. `ref0`: the lanes' reference on channel 0 at t.
template <class Batch>
void lane_gains(const EnsembleSetup& s, double t, const double* ref0, double* gains) {
  constexpr std::size_t W = Batch::size;
  std::copy(s.gains0.begin(), s.gains0.end(), gains);
  for (const LaneSchedule& e : s.schedules) {
    Batch on(t);
    if (e.signal == kScheduleReference) {
      on = Batch::load_unaligned(ref0);
    } else if (e.signal >= 0) {
      alignas(64) std::array<double, W> v;
      s.plant->scheduling_signal(static_cast<std::size_t>(e.signal), t, v.data());
      on = Batch::load_aligned(v.data());
    }
    const auto knot = [&e](std::size_t i) { return Batch::load_unaligned(&e.knots[i * W]); };
    const auto value = [&e](std::size_t i) { return Batch::load_unaligned(&e.values[i * W]); };
    schedule_value(e.n, knot, value, on).store_unaligned(gains + e.gain * W);
  }
}

}  // namespace vsclab::detail
