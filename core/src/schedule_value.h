#pragma once
/// \file schedule_value.h
/// (internal) A gain schedule's value (gain_schedule.h), written once for one case
/// (GainSchedule::at, T = double) and for W lanes (the ensemble's lane sample, T a SIMD batch,
/// each lane with its own knots and values, the same number of them):
///
///   p(s) = v_0 for s ≤ s_0,  p(s) = v_{n−1} for s ≥ s_{n−1},
///   p(s) = v_i + (v_{i+1} − v_i) · ((s − s_i)/(s_{i+1} − s_i))   for s_i ≤ s < s_{i+1}.
///
/// Every interval's value is computed and the one holding s selected, so a lane's value is the
/// operations of its own interval, in the same order as for one case: the same bits.

#include <cstddef>

#include "vsclab/core/lanes.h"

namespace vsclab::detail {

/// The value at s of the schedule with knots k(0) < … < k(n−1) and values v(0 … n−1), n ≥ 2
/// (k(i) and v(i) of type T).
template <class T, class Knot, class Value>
T schedule_value(std::size_t n, Knot k, Value v, T s) {
  using Ops = lane::Ops<T>;
  T out = v(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const T lo = k(i), hi = k(i + 1), v_lo = v(i), v_hi = v(i + 1);
    const T w = (s - lo) / (hi - lo);
    out = Ops::select((s >= lo) & (s < hi), v_lo + (v_hi - v_lo) * w, out);
  }
  return Ops::select(s <= k(0), v(0), out);
}

/// schedule_value on the batches of Arch, for the tests: W schedules of n knots each, their
/// knots and values as lane arrays (knot i of lane l at [i · W + l]), at m signal values per lane
/// (s[j · W + l]) into out (the same layout). Defined in lanes_instances.inc.
template <LaneArch Arch>
void lane_schedule_values_of(std::size_t n, const double* knots, const double* values,
                             std::size_t m, const double* s, double* out);

}  // namespace vsclab::detail
