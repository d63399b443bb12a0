#pragma once
/// \file metrics_accumulator.h
/// The online computation of a run's metrics (metrics.h; definitions in docs/metrics.md), fed by
/// the simulator at every integration step. Public so that a hand-written loop (the benchmark's
/// fused Test 2 loop) computes the same metrics by the same code.
///
/// Written once over the scalar type T: double for one case (MetricsAccumulator), a SIMD batch of
/// W doubles for W cases stepped side by side (the ensemble engine, which instantiates it in its
/// per-architecture units). Each lane's arithmetic is the one case's, in the same order: a new
/// maximum or a settled error is a select per lane, and what a metric records at a rare event
/// (an exceedance interval, a profile window, the aux signals at a peak) is kept per lane. The
/// lanes share the time grid and the settings, except for the reaching and exceedance bands.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "vsclab/core/lanes.h"
#include "vsclab/core/metrics.h"
#include "vsclab/core/run_settings.h"
#include "vsclab/core/span.h"

namespace vsclab {

/// Online statistics of one signal over the window: what the tracked output's and the plant's
/// metrics (Statistic) need. Welford's update for the mean and the variance. A signal read only
/// as a flag (Fraction, Onsets) skips the moments (`flag_only`): one division less per step.
template <class T>
struct BasicSignalStats {
  using Ops = lane::Ops<T>;
  std::int64_t n = 0;
  T set = T(0.0), onsets = T(0.0);  ///< counts (exact as doubles up to 2^53)
  T mean = T(0.0), m2 = T(0.0), min = T(0.0), max = T(0.0), sum2 = T(0.0), max_abs = T(0.0);
  lane::Mask<T> was_set = lane::Mask<T>(false);
  bool flag_only = false;

  void add(const T& v) {
    ++n;
    const lane::Mask<T> on = v != T(0.0);
    onsets = onsets + Ops::select(on && !was_set, T(1.0), T(0.0));
    set = set + Ops::select(on, T(1.0), T(0.0));
    was_set = on;
    if (flag_only) return;
    const T d = v - mean;
    mean = mean + d / T(static_cast<double>(n));
    m2 = m2 + d * (v - mean);
    min = n == 1 ? v : lane::min(min, v);
    max = n == 1 ? v : lane::max(max, v);
    sum2 = sum2 + v * v;
    max_abs = lane::max(max_abs, Ops::abs(v));
  }
  /// The statistic of lane l.
  double value(Statistic s, std::size_t l = 0) const;
};
using SignalStats = BasicSignalStats<double>;

/// What the simulator hands the accumulator at every step (true output, not the measurement).
template <class T>
struct BasicStepSample {
  double t = 0.0;
  T r{};       ///< reference of the tracked channel
  T y{};       ///< tracked output y_0
  T sigma{};   ///< σ of the slot's surface on the true output
  T cmd{};     ///< controller command, channel 0
  T effort{};  ///< plant input after the saturation (without the disturbance), channel 0
  lane::Mask<T> saturated{};
  std::span<const T> plant_signals;  ///< the plant's metric signals (Plant::metric_signals)
};
using StepSample = BasicStepSample<double>;

/// Online metrics over the evaluation window (metrics.h), one add() per integration step. add()
/// is inline (it runs at every step); the rest is in metrics_accumulator_impl.h (core/src),
/// instantiated for double in metrics_accumulator.cpp.
template <class T>
class BasicMetricsAccumulator {
 public:
  using Ops = lane::Ops<T>;
  using Mask = lane::Mask<T>;
  static constexpr std::size_t W = lane::width<T>();

  /// `reach_band`: per lane; the other settings are every lane's, the exceedance band
  /// s.exceed_band too.
  BasicMetricsAccumulator(const RunSettings& s, T reach_band, std::vector<std::string> aux_names,
                          std::vector<PlantMetric> plant_metrics, std::size_t plant_signals)
      : BasicMetricsAccumulator(s, reach_band, T(s.exceed_band), std::move(aux_names),
                                std::move(plant_metrics), plant_signals) {}
  /// `reach_band` and `exceed_band` per lane (a lane's exceedances are not analysed where its
  /// band is 0, as RunSettings::exceed_band says); the other settings are every lane's.
  BasicMetricsAccumulator(const RunSettings& s, T reach_band, T exceed_band,
                          std::vector<std::string> aux_names,
                          std::vector<PlantMetric> plant_metrics, std::size_t plant_signals);

  /// Returns, per lane, whether the plant's aux signals at this sample are wanted (a new maximum
  /// of the run, of a profile window or of an exceedance interval); the caller then calls
  /// store_aux() for each such lane.
  Mask add(const BasicStepSample<T>& k) {
    const T e = k.y - k.r;
    const T ae = Ops::abs(e);
    add_reaching(k.t, ae);
    last_t_ = k.t;
    if (k.t < s_.t_eval_start_s - 1e-12 * std::max(1.0, std::fabs(k.t))) return Mask(false);
    if (n_ == 0) first_t_ = k.t;
    ++n_;
    const Mask new_max = n_ == 1 ? Mask(true) : ae > max_abs_error_;
    Mask want = new_max;
    if (Ops::any(new_max)) {
      max_abs_error_ = Ops::select(new_max, ae, max_abs_error_);
      t_max_abs_error_ = Ops::select(new_max, T(k.t), t_max_abs_error_);
      for (std::size_t l = 0; l < W; ++l)
        if (Ops::get(new_max, l)) lanes_[l].pending_max = true;
    }
    sum_e2_ = sum_e2_ + e * e;
    block_sum_ = block_sum_ + e;
    if (++block_n_ == block_)
      errors_.push_back(block_sum_ / T(static_cast<double>(block_))), block_sum_ = T(0.0),
                                                                      block_n_ = 0;
    output_.add(k.y);
    for (std::size_t i = 0; i < plant_.size(); ++i) plant_[i].add(k.plant_signals[i]);
    add_sigma(k.sigma);
    saturated_ = saturated_ + Ops::select(k.saturated, T(1.0), T(0.0));
    sum_cmd2_ = sum_cmd2_ + k.cmd * k.cmd;
    command_peak_ = lane::max(command_peak_, Ops::abs(k.cmd));
    if (n_ > 1) tv_ = tv_ + Ops::abs(k.cmd - last_cmd_);
    last_cmd_ = k.cmd;
    sum_in2_ = sum_in2_ + k.effort * k.effort;
    effort_peak_ = lane::max(effort_peak_, Ops::abs(k.effort));
    if (exceed_any_) {
      const Mask w = add_exceedance(k.t, ae);
      want = want || w;
    }
    if (s_.profile_window_s > 0.0) {
      const Mask w = add_profile(k.t, e, ae);
      want = want || w;
    }
    return want;
  }

  /// Copies lane l's aux values into its pending targets (no allocation once their sizes are
  /// set).
  void store_aux(const std::vector<double>& values, std::size_t l = 0);

  /// The metrics of lane l's window, once per lane (its records are handed over). A lane may be
  /// finished before the others (its run ended); what is added after that is not read.
  Metrics finish(std::size_t l = 0);

  /// The chattering frequencies of the lanes l < n where active[l] and not yet finished, all on
  /// the batches at once (core/src/lane_spectrum.h: the bits of each lane's own transform), for
  /// their finish() to read: call it after the last add. For W lanes only.
  void lane_spectra(const std::array<bool, W>& active, std::size_t n);

 private:
  /// What is kept per lane: its records and their pending aux values.
  struct Lane {
    Metrics m;  ///< the exceedance intervals, the profile windows, the aux values at the max
    std::vector<std::vector<double>> window_aux;  ///< the profile windows' aux storage
    bool in_exceed = false, pending_max = false, pending_exceed = false, pending_window = false;
    bool finished = false;
    bool has_chatter = false;  ///< chatter holds the lane's chattering frequency (lane_spectra)
    double chatter = 0.0;
  };

  /// Reaching: the last time |e| came inside the band, counted from reach_from_s.
  void add_reaching(double t, const T& ae) {
    if (t < reach_start_) return;
    const Mask outside = ae > reach_band_;
    ever_outside_ = ever_outside_ || outside;
    settle_t_ = Ops::select(!outside && !settled_, T(t), settle_t_);
    settled_ = !outside;
  }
  void add_sigma(const T& sigma) {
    max_abs_sigma_ = lane::max(max_abs_sigma_, Ops::abs(sigma));
    sum_sigma2_ = sum_sigma2_ + sigma * sigma;
    if (n_ > 1) max_abs_sigma_dot_ = lane::max(max_abs_sigma_dot_, Ops::abs(sigma - last_sigma_));
    last_sigma_ = sigma;
  }
  Mask add_exceedance(double t, const T& ae) {
    const Mask over = (ae > exceed_band_) && exceed_on_;
    if (!Ops::any(over)) {
      for (Lane& ln : lanes_) ln.in_exceed = false;
      return Mask(false);
    }
    exceed_ = exceed_ + Ops::select(over, T(1.0), T(0.0));
    std::array<double, W> want{};
    for (std::size_t l = 0; l < W; ++l) want[l] = exceed_lane(lanes_[l], t, Ops::get(ae, l), l);
    return Ops::load(want.data()) != T(0.0);
  }
  /// The exceedance record of lane l at |e| = ae; true when its aux values are wanted.
  bool exceed_lane(Lane& ln, double t, double ae, std::size_t l) const;
  Mask add_profile(double t, const T& e, const T& ae) {
    // The window index floor((t − t_eval_start)/w + 1e-9) changes only at a window boundary:
    // it is evaluated at the first sample at or after window_check_t_, a time safely before
    // the next boundary (1e-6 w ahead), and holds in between. Same windows, no division and
    // no floor per step.
    Mask want(false);
    bool opened = false;
    if (!(t < window_check_t_)) [[unlikely]] {
      opened = check_window(t, ae);
      want = Mask(opened);
    }
    if (!opened) {
      want = ae > window_max_;
      if (Ops::any(want)) {
        window_max_ = Ops::select(want, ae, window_max_);
        window_t_peak_ = Ops::select(want, T(t), window_t_peak_);
        for (std::size_t l = 0; l < W; ++l)
          if (Ops::get(want, l)) lanes_[l].pending_window = true;
      }
    }
    window_e2_ = window_e2_ + e * e;
    ++window_n_;
    return want;
  }
  /// At a window boundary: the window index, and a new window if it changed (then true).
  [[gnu::noinline]] bool check_window(double t, const T& ae);
  /// The open window's peak and RMS error into lane l's record.
  void close_window(std::size_t l);

  const RunSettings& s_;
  T reach_band_;
  T exceed_band_;
  Mask exceed_on_;  ///< the lanes whose exceedances are analysed (their band > 0)
  bool exceed_any_;
  double reach_start_;
  std::array<Lane, W> lanes_;
  std::vector<T> errors_;  ///< block means of e, for the spectrum
  std::int64_t block_ = 1, block_n_ = 0;
  T block_sum_ = T(0.0);
  // The open profile window.
  T window_e2_ = T(0.0), window_max_ = T(0.0), window_t_peak_ = T(0.0);
  std::int64_t window_n_ = 0;
  std::size_t windows_ = 0;    ///< profile windows opened
  double window_start_ = 0.0;  ///< the open window's start
  /// Re-evaluate the window index from here.
  double window_check_t_ = -std::numeric_limits<double>::infinity();
  BasicSignalStats<T> output_;
  std::vector<BasicSignalStats<T>> plant_;
  std::vector<PlantMetric> plant_metrics_;
  std::int64_t n_ = 0;
  T max_abs_error_ = T(0.0), t_max_abs_error_ = T(0.0);
  T max_abs_sigma_ = T(0.0), max_abs_sigma_dot_ = T(0.0), command_peak_ = T(0.0);
  T effort_peak_ = T(0.0);
  T saturated_ = T(0.0), exceed_ = T(0.0);
  T sum_e2_ = T(0.0), sum_cmd2_ = T(0.0), sum_in2_ = T(0.0), tv_ = T(0.0), last_cmd_ = T(0.0);
  T sum_sigma2_ = T(0.0), last_sigma_ = T(0.0), settle_t_ = T(0.0);
  double first_t_ = 0, last_t_ = 0;
  Mask ever_outside_ = Mask(false), settled_ = Mask(false);
};

using MetricsAccumulator = BasicMetricsAccumulator<double>;
extern template struct BasicSignalStats<double>;
extern template class BasicMetricsAccumulator<double>;

}  // namespace vsclab
