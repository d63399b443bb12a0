#pragma once
/// \file metrics.h
/// Run metrics, computed online at every integration step, over the
/// evaluation window t ≥ t_eval_start_s unless stated. `e = y − r` is the error of the TRUE
/// plant output y (not the measurement). "[y]" is the unit of the controlled output (N for the
/// pantograph's contact force), "[u]" the unit of the controller command. Only the error is kept
/// (block-averaged to at most 2^16 values) for its spectrum; nothing else is stored. Every metric,
/// its unit and its definition is listed by metric_infos() and in docs/metrics.md.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vsclab {

/// One interval where |e| > exceed_band.
struct Exceedance {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double t_peak_s = 0.0;
  double peak_abs_error = 0.0;
  /// The plant's auxiliary signals (e.g. train speed) at the peak, named by Metrics::aux_names.
  std::vector<double> aux_at_peak;
};

/// max and RMS of |e| over one window of the error profile (RunSettings::profile_window_s).
struct ProfileWindow {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double t_peak_s = 0.0;
  double max_abs_error = 0.0;
  double rms_error = 0.0;
  std::vector<double> aux_at_peak;  ///< named by Metrics::aux_names
};

struct Metrics {
  double max_abs_error = 0.0;        ///< max |e|                                [y]
  double t_max_abs_error_s = 0.0;    ///< when max |e| happened                  [s]
  double rms_error = 0.0;            ///< sqrt(mean e²)                          [y]
  double mean_force = 0.0;           ///< mean y  (F_m)                          [y]
  double std_force = 0.0;            ///< standard deviation of y (σ)            [y]
  double min_force = 0.0;            ///< min y                                  [y]
  double max_force = 0.0;            ///< max y                                  [y]
  double stat_min_force = 0.0;       ///< F_m − 3σ                               [y]
  double stat_max_force = 0.0;       ///< F_m + 3σ                               [y]
  double contact_loss_fraction = 0;  ///< fraction of window samples with contact lost  [1]
  double contact_loss_events = 0;    ///< number of contact-loss onsets in the window   [1]
  double reaching_time_s =
      0.0;  ///< time from t0 until |e| ≤ reach_band for the rest of the run (NaN: never) [s]
  double command_rms = 0.0;          ///< RMS of the controller command          [u]
  double command_peak = 0.0;         ///< max |command|                          [u]
  double command_tv_per_s = 0.0;     ///< Σ|Δcommand| / window length            [u/s]
  double chatter_frequency_hz = 0;   ///< largest spectral peak of e above chatter_min_hz [Hz]
                                     ///< (e averaged over blocks of steps to at most 2^16 samples)
  double effort_rms = 0.0;           ///< RMS of the plant input (after saturation)  [plant input]
  double effort_peak = 0.0;          ///< max |plant input|                      [plant input]
  double saturation_fraction = 0.0;  ///< fraction of window samples with the saturation active [1]
  double exceed_fraction = 0.0;      ///< fraction of window samples with |e| > exceed_band [1]
  double eval_duration_s = 0.0;      ///< length of the evaluation window        [s]
  double eval_samples = 0.0;         ///< samples in the window                  [1]
  std::vector<Exceedance> exceedances;  ///< intervals with |e| > exceed_band (if exceed_band > 0)
  std::vector<std::string> aux_names;   ///< names of the plant's auxiliary signals below
  std::vector<double> aux_at_max;       ///< plant aux signals at t_max_abs_error_s
  std::vector<ProfileWindow> profile;   ///< error per window of profile_window_s (if > 0)
};

struct MetricInfo {
  const char* name;
  const char* unit;  ///< "[y]" output unit, "[u]" command unit, "[plant input]", "s", "1", ...
  const char* doc;
  double Metrics::*member;
};

/// Every scalar metric in output order: the one list that summary.json and docs use.
const std::vector<MetricInfo>& metric_infos();
/// The metric called `name`, or nullptr.
const MetricInfo* find_metric(const std::string& name);
/// The names of metric_infos(), in the same order.
const std::vector<std::string>& metric_names();

}  // namespace vsclab
