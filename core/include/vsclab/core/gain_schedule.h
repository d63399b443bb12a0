#pragma once
/// \file gain_schedule.h
/// A gain schedule: a parameter whose value is a piecewise-linear table over a signal the loop
/// knows before it runs — the time, the reference of channel 0, or a scheduling signal the plant
/// declares (the pantograph's train speed, Plant::scheduling_signals()).
///
///   p(s) = v_i + (v_{i+1} − v_i) (s − s_i)/(s_{i+1} − s_i)   for s_i ≤ s ≤ s_{i+1},
///   p(s) = v_0 for s < s_0,  p(s) = v_{n−1} for s > s_{n−1}   (held beyond the end knots),
///
/// with knots s_0 < s_1 < … < s_{n−1} (n ≥ 2) and values v_i. A controller's parameter follows
/// its schedule at every sample instant and is held between samples, like the command
/// (Controller::schedulable_parameters()).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vsclab {

class Plant;

/// The signals a schedule may name besides the plant's own.
inline constexpr const char* kScheduleOnTime = "time";            ///< t [s]
inline constexpr const char* kScheduleOnReference = "reference";  ///< r_0(t), channel 0

/// A schedule's signal resolved on a loop: kScheduleTime, kScheduleReference, or the index of
/// one of the plant's scheduling_signals().
inline constexpr int kScheduleTime = -2, kScheduleReference = -1;

/// `signal` resolved on a loop with `plant` (the names above and the plant's), or none.
std::optional<int> schedule_signal(const Plant& plant, std::string_view signal);
/// The value at t of the resolved signal `index`; `reference` is channel 0's reference at t.
double schedule_signal_value(const Plant& plant, int index, double t, double reference);

struct GainSchedule {
  std::string parameter;       ///< the parameter it sets ("V")
  std::string signal;          ///< "time", "reference" or a plant scheduling signal ("speed")
  std::vector<double> knots;   ///< strictly increasing, at least two, in the signal's unit
  std::vector<double> values;  ///< one per knot, in the parameter's unit

  /// The value at signal value s (the formula above).
  double at(double s) const;
  /// Why the table is not a schedule (fewer than two knots, sizes that differ, a non-finite
  /// entry, knots not strictly increasing, with the offending entries), or "" when it is one.
  std::string problem() const;
};

}  // namespace vsclab
