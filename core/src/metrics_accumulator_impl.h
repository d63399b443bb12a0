#pragma once
/// \file metrics_accumulator_impl.h
/// (internal) The parts of BasicMetricsAccumulator<T> that do not run at every step: the
/// constructor, the window boundaries, the exceedance records, the aux values and the end of the
/// run. Instantiated for double in metrics_accumulator.cpp and for the SIMD batches in the
/// ensemble engine's per-architecture units (ensemble_engine.h).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <type_traits>
#include <utility>

#include "vsclab/core/metrics_accumulator.h"
#include "vsclab/core/spectrum.h"

namespace vsclab {

namespace detail {
/// dominant_frequency_hz of each lane's signal (core/src/lane_spectrum.h, where the ensemble's
/// units include it).
template <class B>
void lane_dominant_frequencies(const std::vector<B>& x, double dt_s, double min_hz,
                               const std::array<bool, B::size>& want,
                               std::array<double, B::size>& out);
}  // namespace detail

template <class T>
double BasicSignalStats<T>::value(Statistic s, std::size_t l) const {
  const auto get = [l](const T& v) { return Ops::get(v, l); };
  const double nd = static_cast<double>(n);
  const double sd = std::sqrt(get(m2) / nd);
  switch (s) {
    case Statistic::Mean:
      return get(mean);
    case Statistic::StdDev:
      return sd;
    case Statistic::Min:
      return get(min);
    case Statistic::Max:
      return get(max);
    case Statistic::MeanMinus3Std:
      return get(mean) - 3.0 * sd;
    case Statistic::MeanPlus3Std:
      return get(mean) + 3.0 * sd;
    case Statistic::Rms:
      return std::sqrt(get(sum2) / nd);
    case Statistic::MaxAbs:
      return get(max_abs);
    case Statistic::Fraction:
      return get(set) / nd;
    case Statistic::Onsets:
      return get(onsets);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

template <class T>
BasicMetricsAccumulator<T>::BasicMetricsAccumulator(const RunSettings& s, T reach_band,
                                                    T exceed_band,
                                                    std::vector<std::string> aux_names,
                                                    std::vector<PlantMetric> plant_metrics,
                                                    std::size_t plant_signals)
    : s_(s),
      reach_band_(reach_band),
      exceed_band_(exceed_band),
      exceed_on_(exceed_band > T(0.0)),
      exceed_any_(Ops::any(exceed_on_)),
      reach_start_(std::max(s.t0_s, s.reach_from_s)),
      plant_(plant_signals),
      plant_metrics_(std::move(plant_metrics)) {
  // A signal that no metric reads other than as a flag needs no moments.
  for (std::size_t i = 0; i < plant_.size(); ++i) {
    bool flag_only = true;
    for (const auto& pm : plant_metrics_)
      if (static_cast<std::size_t>(pm.signal) == i && pm.statistic != Statistic::Fraction &&
          pm.statistic != Statistic::Onsets)
        flag_only = false;
    plant_[i].flag_only = flag_only;
  }
  // The error over the window, for its spectrum; means over blocks of steps keep at most 2^16
  // values (a 2^16-point FFT: resolution 1/window, Nyquist ≥ 2.5 kHz for 10 s at h = 1e-4).
  const double window_steps = (s.t_end_s - s.t_eval_start_s) / s.step_s + 1.0;
  block_ = static_cast<std::int64_t>(std::ceil(window_steps / static_cast<double>(1 << 16)));
  errors_.reserve(static_cast<std::size_t>(window_steps / static_cast<double>(block_)) + 2);
  // Every window's record, with room for its aux values, made here: opening a window in the
  // loop then moves a ready vector in and allocates nothing.
  const auto windows =
      s.profile_window_s > 0.0
          ? static_cast<std::size_t>((s.t_end_s - s.t_eval_start_s) / s.profile_window_s) + 2
          : 0;
  for (Lane& ln : lanes_) {
    for (const auto& pm : plant_metrics_) ln.m.plant_names.push_back(pm.name);
    ln.m.aux_at_max.reserve(aux_names.size());
    ln.m.aux_names = aux_names;
    ln.m.profile.reserve(windows);
    ln.window_aux.resize(windows);
    for (auto& v : ln.window_aux) v.reserve(aux_names.size());
  }
}

template <class T>
bool BasicMetricsAccumulator<T>::exceed_lane(Lane& ln, double t, double ae, std::size_t l) const {
  if (ln.finished) return false;
  const double band = Ops::get(exceed_band_, l);
  if (!(band > 0.0 && ae > band)) {
    ln.in_exceed = false;
    return false;
  }
  std::vector<Exceedance>& ex = ln.m.exceedances;
  bool want = false;
  if (!ln.in_exceed) {
    ln.in_exceed = true;
    ex.push_back({t, t, t, ae, {}});
    want = ln.pending_exceed = true;
  } else if (ae > ex.back().peak_abs_error) {
    ex.back().peak_abs_error = ae;
    ex.back().t_peak_s = t;
    want = ln.pending_exceed = true;
  }
  ex.back().t_end_s = t;
  return want;
}

template <class T>
bool BasicMetricsAccumulator<T>::check_window(double t, const T& ae) {
  const double w = s_.profile_window_s;
  const double raw = std::floor((t - s_.t_eval_start_s) / w + 1e-9);
  window_check_t_ = s_.t_eval_start_s + (raw + 1.0 - 1e-6) * w;
  double idx = raw;
  // The last sample (t = t_end) belongs to the last full window, not to a window of its own.
  if (idx > 0 && s_.t_eval_start_s + idx * w >= s_.t_end_s - 1e-9 * w) idx -= 1;
  const double start = s_.t_eval_start_s + w * idx;
  if (windows_ > 0 && !(start > window_start_ + 0.5 * w)) return false;
  for (std::size_t l = 0; l < W; ++l) close_window(l);
  window_e2_ = T(0.0), window_n_ = 0;
  window_max_ = ae, window_t_peak_ = T(t);
  window_start_ = start, ++windows_;
  for (std::size_t l = 0; l < W; ++l) {
    Lane& ln = lanes_[l];
    if (ln.finished) continue;
    std::vector<ProfileWindow>& p = ln.m.profile;
    p.push_back({start, start + w, t, Ops::get(ae, l), 0.0, {}});
    if (p.size() <= ln.window_aux.size())
      p.back().aux_at_peak = std::move(ln.window_aux[p.size() - 1]);
    p.back().t_end_s = std::min(start + w, s_.t_end_s);
    ln.pending_window = true;
  }
  return true;
}

template <class T>
void BasicMetricsAccumulator<T>::close_window(std::size_t l) {
  Lane& ln = lanes_[l];
  if (ln.finished || ln.m.profile.empty()) return;
  ProfileWindow& p = ln.m.profile.back();
  p.max_abs_error = Ops::get(window_max_, l);
  p.t_peak_s = Ops::get(window_t_peak_, l);
  if (window_n_ > 0)
    p.rms_error = std::sqrt(Ops::get(window_e2_, l) / static_cast<double>(window_n_));
}

template <class T>
void BasicMetricsAccumulator<T>::store_aux(const std::vector<double>& values, std::size_t l) {
  Lane& ln = lanes_[l];
  if (ln.pending_max) ln.m.aux_at_max.assign(values.begin(), values.end());
  if (ln.pending_exceed) ln.m.exceedances.back().aux_at_peak.assign(values.begin(), values.end());
  if (ln.pending_window) ln.m.profile.back().aux_at_peak.assign(values.begin(), values.end());
  ln.pending_max = ln.pending_exceed = ln.pending_window = false;
}

template <class T>
void BasicMetricsAccumulator<T>::lane_spectra(const std::array<bool, W>& active, std::size_t n) {
  if constexpr (!std::is_same_v<T, double>) {
    std::array<bool, W> want{};
    for (std::size_t l = 0; l < W; ++l) want[l] = l < n && active[l] && !lanes_[l].finished;
    std::array<double, W> f{};
    detail::lane_dominant_frequencies(errors_, s_.step_s * static_cast<double>(block_),
                                      s_.chatter_min_hz, want, f);
    for (std::size_t l = 0; l < W; ++l)
      if (want[l]) lanes_[l].chatter = f[l], lanes_[l].has_chatter = true;
  }
}

template <class T>
Metrics BasicMetricsAccumulator<T>::finish(std::size_t l) {
  close_window(l);
  Lane& ln = lanes_[l];
  ln.finished = true;
  Metrics& m = ln.m;
  const double n = static_cast<double>(n_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.eval_samples = n;
  if (n_ == 0) {
    for (const auto& info : metric_infos())
      if (std::string_view(info.name) != "eval_samples") m.*info.member = nan;
    m.eval_samples = 0;
    m.plant_values.assign(plant_metrics_.size(), nan);
    return std::move(m);
  }
  const auto get = [l](const T& v) { return Ops::get(v, l); };
  m.max_abs_error = get(max_abs_error_);
  m.t_max_abs_error_s = get(t_max_abs_error_);
  m.rms_error = std::sqrt(get(sum_e2_) / n);
  m.mean_output = output_.value(Statistic::Mean, l);
  m.std_output = output_.value(Statistic::StdDev, l);
  m.min_output = output_.value(Statistic::Min, l);
  m.max_output = output_.value(Statistic::Max, l);
  m.max_abs_sigma = get(max_abs_sigma_);
  m.rms_sigma = std::sqrt(get(sum_sigma2_) / n);
  m.max_abs_sigma_dot = get(max_abs_sigma_dot_) / s_.step_s;
  for (const auto& pm : plant_metrics_)
    m.plant_values.push_back(plant_[static_cast<std::size_t>(pm.signal)].value(pm.statistic, l));
  m.saturation_fraction = get(saturated_) / n;
  m.exceed_fraction = get(exceed_) / n;
  m.command_rms = std::sqrt(get(sum_cmd2_) / n);
  m.command_peak = get(command_peak_);
  m.effort_rms = std::sqrt(get(sum_in2_) / n);
  m.effort_peak = get(effort_peak_);
  m.eval_duration_s = last_t_ - first_t_;
  m.command_tv_per_s = m.eval_duration_s > 0 ? get(tv_) / m.eval_duration_s : 0.0;
  const double block_s = s_.step_s * static_cast<double>(block_);
  if constexpr (std::is_same_v<T, double>) {
    m.chatter_frequency_hz = dominant_frequency_hz(errors_, block_s, s_.chatter_min_hz);
  } else if (ln.has_chatter) {
    m.chatter_frequency_hz = ln.chatter;
  } else {
    std::vector<double> e(errors_.size());
    for (std::size_t i = 0; i < e.size(); ++i) e[i] = get(errors_[i]);
    m.chatter_frequency_hz = dominant_frequency_hz(e, block_s, s_.chatter_min_hz);
  }
  // Reaching time: the error must be inside the band from then to the end of the run.
  if (!Ops::get(settled_, l))
    m.reaching_time_s = nan;
  else
    m.reaching_time_s = (Ops::get(ever_outside_, l) ? get(settle_t_) : reach_start_) - reach_start_;
  return std::move(m);  // called once per lane: the records are handed over, not copied
}

}  // namespace vsclab
