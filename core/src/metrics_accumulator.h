#pragma once
/// \file metrics_accumulator.h
/// (internal) The online computation of a run's metrics (metrics.h; definitions in
/// docs/metrics.md), fed by the simulator at every integration step.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "vsclab/core/metrics.h"
#include "vsclab/core/run_settings.h"

namespace vsclab::detail {

/// Online metrics of channel 0 over the evaluation window (metrics.h), one add() per
/// integration step. add() is inline (it runs at every step); the rest is in
/// metrics_accumulator.cpp.
class MetricsAccumulator {
 public:
  MetricsAccumulator(const RunSettings& s, double reach_band, std::vector<std::string> aux_names);

  /// Returns true when the plant's aux signals at this sample are wanted (a new maximum of the
  /// run, of a profile window or of an exceedance interval); the caller then calls store_aux().
  bool add(double t, double r, double y, double cmd, double plant_in, bool lost, bool saturated) {
    const double e = y - r;
    const double ae = std::fabs(e);
    if (ae > reach_band_)
      ever_outside_ = true, settled_ = false;
    else if (!settled_)
      settled_ = true, settle_t_ = t;
    last_t_ = t;
    if (t < s_.t_eval_start_s - 1e-12 * std::max(1.0, std::fabs(t))) return false;
    if (n_ == 0) first_t_ = t;
    ++n_;
    bool want = false;
    if (n_ == 1 || ae > m_.max_abs_error) {
      m_.max_abs_error = ae, m_.t_max_abs_error_s = t;
      want = pending_max_ = true;
    }
    sum_e2_ += e * e;
    block_sum_ += e;
    if (++block_n_ == block_)
      errors_.push_back(block_sum_ / static_cast<double>(block_)), block_sum_ = 0.0, block_n_ = 0;
    const double d = y - mean_;  // Welford
    mean_ += d / static_cast<double>(n_);
    m2_ += d * (y - mean_);
    m_.min_force = n_ == 1 ? y : std::min(m_.min_force, y);
    m_.max_force = n_ == 1 ? y : std::max(m_.max_force, y);
    if (lost) {
      ++lost_;
      if (!was_lost_) m_.contact_loss_events += 1;
    }
    was_lost_ = lost;
    if (saturated) ++saturated_;
    sum_cmd2_ += cmd * cmd;
    m_.command_peak = std::max(m_.command_peak, std::fabs(cmd));
    if (n_ > 1) tv_ += std::fabs(cmd - last_cmd_);
    last_cmd_ = cmd;
    sum_in2_ += plant_in * plant_in;
    m_.effort_peak = std::max(m_.effort_peak, std::fabs(plant_in));
    if (s_.exceed_band > 0.0) {
      if (ae > s_.exceed_band) {
        ++exceed_;
        if (!in_exceed_) {
          in_exceed_ = true;
          m_.exceedances.push_back({t, t, t, ae, {}});
          want = pending_exceed_ = true;
        } else if (ae > m_.exceedances.back().peak_abs_error) {
          m_.exceedances.back().peak_abs_error = ae;
          m_.exceedances.back().t_peak_s = t;
          want = pending_exceed_ = true;
        }
        m_.exceedances.back().t_end_s = t;
      } else {
        in_exceed_ = false;
      }
    }
    if (s_.profile_window_s > 0.0) {
      // The window index floor((t − t_eval_start)/w + 1e-9) changes only at a window boundary:
      // it is evaluated at the first sample at or after window_check_t_, a time safely before
      // the next boundary (1e-6 w ahead), and holds in between. Same windows, no division and
      // no floor per step.
      bool opened = false;
      if (!(t < window_check_t_)) [[unlikely]] {
        opened = check_window(t, ae);
        want |= opened;
      }
      if (!opened && ae > m_.profile.back().max_abs_error) {
        m_.profile.back().max_abs_error = ae, m_.profile.back().t_peak_s = t;
        want = pending_window_ = true;
      }
      window_e2_ += e * e;
      ++window_n_;
    }
    return want;
  }

  /// At a window boundary: the window index, and a new window if it changed (then true).
  [[gnu::noinline]] bool check_window(double t, double ae);

  /// Copies the aux values into the pending targets (no allocation once their sizes are set).
  void store_aux(const std::vector<double>& values);

  /// The metrics of the window; called once, at the end (the records are handed over).
  Metrics finish();

 private:
  void close_window();

  const RunSettings& s_;
  double reach_band_;
  double window_e2_ = 0.0;
  std::vector<double> errors_;
  std::vector<std::vector<double>>
      window_aux_;  ///< the profile windows' aux storage, sized up front
  std::int64_t block_ = 1, block_n_ = 0;
  double block_sum_ = 0.0;
  std::int64_t window_n_ = 0;
  double window_check_t_ =
      -std::numeric_limits<double>::infinity();  ///< re-evaluate the window index from here
  bool pending_max_ = false, pending_exceed_ = false, pending_window_ = false;
  Metrics m_;
  std::int64_t n_ = 0, lost_ = 0, saturated_ = 0, exceed_ = 0;
  double sum_e2_ = 0, mean_ = 0, m2_ = 0, sum_cmd2_ = 0, sum_in2_ = 0, tv_ = 0, last_cmd_ = 0;
  double first_t_ = 0, last_t_ = 0, settle_t_ = 0;
  bool was_lost_ = false, in_exceed_ = false, ever_outside_ = false, settled_ = false;
};

}  // namespace vsclab::detail
