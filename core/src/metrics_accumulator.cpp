#include "vsclab/core/metrics_accumulator.h"

#include "vsclab/core/spectrum.h"

namespace vsclab {

double SignalStats::value(Statistic s) const {
  switch (s) {
    case Statistic::Mean:
      return mean;
    case Statistic::StdDev:
      return std_dev();
    case Statistic::Min:
      return min;
    case Statistic::Max:
      return max;
    case Statistic::MeanMinus3Std:
      return mean - 3.0 * std_dev();
    case Statistic::MeanPlus3Std:
      return mean + 3.0 * std_dev();
    case Statistic::Rms:
      return std::sqrt(sum2 / static_cast<double>(n));
    case Statistic::MaxAbs:
      return max_abs;
    case Statistic::Fraction:
      return static_cast<double>(set) / static_cast<double>(n);
    case Statistic::Onsets:
      return static_cast<double>(onsets);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

MetricsAccumulator::MetricsAccumulator(const RunSettings& s, double reach_band,
                                       std::vector<std::string> aux_names,
                                       std::vector<PlantMetric> plant_metrics,
                                       std::size_t plant_signals)
    : s_(s),
      reach_band_(reach_band),
      reach_start_(std::max(s.t0_s, s.reach_from_s)),
      plant_(plant_signals),
      plant_metrics_(std::move(plant_metrics)) {
  for (const auto& pm : plant_metrics_) m_.plant_names.push_back(pm.name);
  // A signal that no metric reads other than as a flag needs no moments.
  for (std::size_t i = 0; i < plant_.size(); ++i) {
    bool flag_only = true;
    for (const auto& pm : plant_metrics_)
      if (static_cast<std::size_t>(pm.signal) == i && pm.statistic != Statistic::Fraction &&
          pm.statistic != Statistic::Onsets)
        flag_only = false;
    plant_[i].flag_only = flag_only;
  }
  m_.aux_at_max.reserve(aux_names.size());
  m_.aux_names = std::move(aux_names);
  // The error over the window, for its spectrum; means over blocks of steps keep at most 2^16
  // values (a 2^16-point FFT: resolution 1/window, Nyquist ≥ 2.5 kHz for 10 s at h = 1e-4).
  const double window_steps = (s.t_end_s - s.t_eval_start_s) / s.step_s + 1.0;
  block_ = static_cast<std::int64_t>(std::ceil(window_steps / static_cast<double>(1 << 16)));
  errors_.reserve(static_cast<std::size_t>(window_steps / static_cast<double>(block_)) + 2);
  if (s.profile_window_s > 0.0) {
    // Every window's record, with room for its aux values, made here: opening a window in the
    // loop then moves a ready vector in and allocates nothing.
    const auto windows =
        static_cast<std::size_t>((s.t_end_s - s.t_eval_start_s) / s.profile_window_s) + 2;
    m_.profile.reserve(windows);
    window_aux_.resize(windows);
    for (auto& v : window_aux_) v.reserve(m_.aux_names.size());
  }
}

bool MetricsAccumulator::check_window(double t, double ae) {
  const double w = s_.profile_window_s;
  const double raw = std::floor((t - s_.t_eval_start_s) / w + 1e-9);
  window_check_t_ = s_.t_eval_start_s + (raw + 1.0 - 1e-6) * w;
  double idx = raw;
  // The last sample (t = t_end) belongs to the last full window, not to a window of its own.
  if (idx > 0 && s_.t_eval_start_s + idx * w >= s_.t_end_s - 1e-9 * w) idx -= 1;
  const double start = s_.t_eval_start_s + w * idx;
  if (!m_.profile.empty() && !(start > m_.profile.back().t_start_s + 0.5 * w)) return false;
  close_window();
  m_.profile.push_back({start, start + w, t, ae, 0.0, {}});
  if (m_.profile.size() <= window_aux_.size())
    m_.profile.back().aux_at_peak = std::move(window_aux_[m_.profile.size() - 1]);
  m_.profile.back().t_end_s = std::min(start + w, s_.t_end_s);
  pending_window_ = true;
  return true;
}

void MetricsAccumulator::store_aux(const std::vector<double>& values) {
  if (pending_max_) m_.aux_at_max.assign(values.begin(), values.end());
  if (pending_exceed_) m_.exceedances.back().aux_at_peak.assign(values.begin(), values.end());
  if (pending_window_) m_.profile.back().aux_at_peak.assign(values.begin(), values.end());
  pending_max_ = pending_exceed_ = pending_window_ = false;
}

Metrics MetricsAccumulator::finish() {
  close_window();
  const double n = static_cast<double>(n_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m_.eval_samples = n;
  if (n_ == 0) {
    for (const auto& info : metric_infos())
      if (std::string_view(info.name) != "eval_samples") m_.*info.member = nan;
    m_.eval_samples = 0;
    m_.plant_values.assign(plant_metrics_.size(), nan);
    return m_;
  }
  m_.rms_error = std::sqrt(sum_e2_ / n);
  m_.mean_output = output_.mean;
  m_.std_output = output_.std_dev();
  m_.min_output = output_.min;
  m_.max_output = output_.max;
  m_.rms_sigma = std::sqrt(sum_sigma2_ / n);
  m_.max_abs_sigma_dot /= s_.step_s;
  for (const auto& pm : plant_metrics_)
    m_.plant_values.push_back(plant_[static_cast<std::size_t>(pm.signal)].value(pm.statistic));
  m_.saturation_fraction = static_cast<double>(saturated_) / n;
  m_.exceed_fraction = static_cast<double>(exceed_) / n;
  m_.command_rms = std::sqrt(sum_cmd2_ / n);
  m_.effort_rms = std::sqrt(sum_in2_ / n);
  m_.eval_duration_s = last_t_ - first_t_;
  m_.command_tv_per_s = m_.eval_duration_s > 0 ? tv_ / m_.eval_duration_s : 0.0;
  m_.chatter_frequency_hz =
      dominant_frequency_hz(errors_, s_.step_s * static_cast<double>(block_), s_.chatter_min_hz);
  // Reaching time: the error must be inside the band from then to the end of the run.
  if (!settled_)
    m_.reaching_time_s = nan;
  else
    m_.reaching_time_s = (ever_outside_ ? settle_t_ : reach_start_) - reach_start_;
  return std::move(m_);  // called once, at the end: the records are handed over, not copied
}

void MetricsAccumulator::close_window() {
  if (!m_.profile.empty() && window_n_ > 0)
    m_.profile.back().rms_error = std::sqrt(window_e2_ / window_n_);
  window_e2_ = 0.0, window_n_ = 0;
}

}  // namespace vsclab
