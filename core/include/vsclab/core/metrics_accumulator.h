#pragma once
/// \file metrics_accumulator.h
/// The online computation of a run's metrics (metrics.h; definitions in docs/metrics.md), fed by
/// the simulator at every integration step. Public so that a hand-written loop (the benchmark's
/// fused Test 2 loop) computes the same metrics by the same code.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "vsclab/core/metrics.h"
#include "vsclab/core/run_settings.h"
#include "vsclab/core/span.h"

namespace vsclab {

/// Online statistics of one signal over the window: what the tracked output's and the plant's
/// metrics (Statistic) need. Welford's update for the mean and the variance. A signal read only
/// as a flag (Fraction, Onsets) skips the moments (`flag_only`): one division less per step.
struct SignalStats {
  std::int64_t n = 0, set = 0, onsets = 0;
  double mean = 0.0, m2 = 0.0, min = 0.0, max = 0.0, sum2 = 0.0, max_abs = 0.0;
  bool was_set = false;
  bool flag_only = false;

  void add(double v) {
    ++n;
    const bool on = v != 0.0;
    if (on && !was_set) ++onsets;
    if (on) ++set;
    was_set = on;
    if (flag_only) return;
    const double d = v - mean;
    mean += d / static_cast<double>(n);
    m2 += d * (v - mean);
    min = n == 1 ? v : std::min(min, v);
    max = n == 1 ? v : std::max(max, v);
    sum2 += v * v;
    max_abs = std::max(max_abs, std::fabs(v));
  }
  double std_dev() const { return std::sqrt(m2 / static_cast<double>(n)); }
  double value(Statistic s) const;
};

/// What the simulator hands the accumulator at every step (true output, not the measurement).
struct StepSample {
  double t = 0.0;
  double r = 0.0;       ///< reference of the tracked channel
  double y = 0.0;       ///< tracked output y_0
  double sigma = 0.0;   ///< σ of the slot's surface on the true output
  double cmd = 0.0;     ///< controller command, channel 0
  double effort = 0.0;  ///< plant input after the saturation (without the disturbance), channel 0
  bool saturated = false;
  ConstSpan plant_signals;  ///< the plant's metric signals (Plant::metric_signals)
};

/// Online metrics over the evaluation window (metrics.h), one add() per integration step. add()
/// is inline (it runs at every step); the rest is in metrics_accumulator.cpp.
class MetricsAccumulator {
 public:
  MetricsAccumulator(const RunSettings& s, double reach_band, std::vector<std::string> aux_names,
                     std::vector<PlantMetric> plant_metrics, std::size_t plant_signals);

  /// Returns true when the plant's aux signals at this sample are wanted (a new maximum of the
  /// run, of a profile window or of an exceedance interval); the caller then calls store_aux().
  bool add(const StepSample& k) {
    const double e = k.y - k.r;
    const double ae = std::fabs(e);
    add_reaching(k.t, ae);
    last_t_ = k.t;
    if (k.t < s_.t_eval_start_s - 1e-12 * std::max(1.0, std::fabs(k.t))) return false;
    if (n_ == 0) first_t_ = k.t;
    ++n_;
    bool want = false;
    if (n_ == 1 || ae > m_.max_abs_error) {
      m_.max_abs_error = ae, m_.t_max_abs_error_s = k.t;
      want = pending_max_ = true;
    }
    sum_e2_ += e * e;
    block_sum_ += e;
    if (++block_n_ == block_)
      errors_.push_back(block_sum_ / static_cast<double>(block_)), block_sum_ = 0.0, block_n_ = 0;
    output_.add(k.y);
    for (std::size_t i = 0; i < plant_.size(); ++i) plant_[i].add(k.plant_signals[i]);
    add_sigma(k.sigma);
    if (k.saturated) ++saturated_;
    sum_cmd2_ += k.cmd * k.cmd;
    m_.command_peak = std::max(m_.command_peak, std::fabs(k.cmd));
    if (n_ > 1) tv_ += std::fabs(k.cmd - last_cmd_);
    last_cmd_ = k.cmd;
    sum_in2_ += k.effort * k.effort;
    m_.effort_peak = std::max(m_.effort_peak, std::fabs(k.effort));
    if (s_.exceed_band > 0.0) want |= add_exceedance(k.t, ae);
    if (s_.profile_window_s > 0.0) want |= add_profile(k.t, e, ae);
    return want;
  }

  /// Copies the aux values into the pending targets (no allocation once their sizes are set).
  void store_aux(const std::vector<double>& values);

  /// The metrics of the window; called once, at the end (the records are handed over).
  Metrics finish();

 private:
  /// Reaching: the last time |e| came inside the band, counted from reach_from_s.
  void add_reaching(double t, double ae) {
    if (t < reach_start_) return;
    if (ae > reach_band_)
      ever_outside_ = true, settled_ = false;
    else if (!settled_)
      settled_ = true, settle_t_ = t;
  }
  void add_sigma(double sigma) {
    m_.max_abs_sigma = std::max(m_.max_abs_sigma, std::fabs(sigma));
    sum_sigma2_ += sigma * sigma;
    if (n_ > 1)
      m_.max_abs_sigma_dot = std::max(m_.max_abs_sigma_dot, std::fabs(sigma - last_sigma_));
    last_sigma_ = sigma;
  }
  bool add_exceedance(double t, double ae) {
    if (!(ae > s_.exceed_band)) {
      in_exceed_ = false;
      return false;
    }
    ++exceed_;
    bool want = false;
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
    return want;
  }
  bool add_profile(double t, double e, double ae) {
    // The window index floor((t − t_eval_start)/w + 1e-9) changes only at a window boundary:
    // it is evaluated at the first sample at or after window_check_t_, a time safely before
    // the next boundary (1e-6 w ahead), and holds in between. Same windows, no division and
    // no floor per step.
    bool want = false, opened = false;
    if (!(t < window_check_t_)) [[unlikely]] {
      opened = check_window(t, ae);
      want = opened;
    }
    if (!opened && ae > m_.profile.back().max_abs_error) {
      m_.profile.back().max_abs_error = ae, m_.profile.back().t_peak_s = t;
      want = pending_window_ = true;
    }
    window_e2_ += e * e;
    ++window_n_;
    return want;
  }
  /// At a window boundary: the window index, and a new window if it changed (then true).
  [[gnu::noinline]] bool check_window(double t, double ae);
  void close_window();

  const RunSettings& s_;
  double reach_band_, reach_start_;
  double window_e2_ = 0.0;
  std::vector<double> errors_;
  std::vector<std::vector<double>>
      window_aux_;  ///< the profile windows' aux storage, sized up front
  std::int64_t block_ = 1, block_n_ = 0;
  double block_sum_ = 0.0;
  std::int64_t window_n_ = 0;
  /// Re-evaluate the window index from here.
  double window_check_t_ = -std::numeric_limits<double>::infinity();
  bool pending_max_ = false, pending_exceed_ = false, pending_window_ = false;
  Metrics m_;
  SignalStats output_;
  std::vector<SignalStats> plant_;
  std::vector<PlantMetric> plant_metrics_;
  std::int64_t n_ = 0, saturated_ = 0, exceed_ = 0;
  double sum_e2_ = 0, sum_cmd2_ = 0, sum_in2_ = 0, tv_ = 0, last_cmd_ = 0;
  double sum_sigma2_ = 0, last_sigma_ = 0;
  double first_t_ = 0, last_t_ = 0, settle_t_ = 0;
  bool in_exceed_ = false, ever_outside_ = false, settled_ = false;
};

}  // namespace vsclab
