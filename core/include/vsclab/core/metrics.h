#pragma once
/// \file metrics.h
/// Run metrics, computed online at every integration step, over the evaluation window
/// t ≥ t_eval_start_s unless stated. Two kinds:
///  - the generic metrics of every run (metric_infos()): the error e = y_0 − r_0 of the tracked
///    channel (channel 0 of the TRUE plant output, not the measurement), the statistics of that
///    output, the sliding variable σ of the controller slot (surface.h, evaluated on the true
///    output at every step) and its rate, the command and the effort, chattering, saturation;
///  - the metrics a plant declares (Plant::metrics(): e.g. the statistics of a quantity of
///    its own): a statistic of one of the plant's metric signals.
/// Every metric says whether lower or higher is better (Better), so that statistics over many
/// runs can name the worst one. "[y]" is the unit of the tracked output, "[u]" the unit of the
/// controller command. Only the error is kept (block-averaged to at most 2^16 values) for its
/// spectrum; nothing else is stored. Every metric, its unit and its definition is listed in
/// docs/metrics.md.

#include <cstdint>
#include <string>
#include <string_view>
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

/// Which way a metric improves: the "worst" of a sweep is its largest value (Lower), its
/// smallest (Higher), or not defined (Neither: a time, a count of samples, a mean).
enum class Better { Lower, Higher, Neither };

/// What a plant metric computes from its signal over the window. Fraction and Onsets read the
/// signal as a flag (non-zero: true).
enum class Statistic {
  Mean,           ///< mean
  StdDev,         ///< standard deviation (population)
  Min,            ///< minimum
  Max,            ///< maximum
  MeanMinus3Std,  ///< mean − 3 standard deviations (a statistical minimum)
  MeanPlus3Std,   ///< mean + 3 standard deviations (a statistical maximum)
  Rms,            ///< root mean square
  MaxAbs,         ///< maximum of the absolute value
  Fraction,       ///< fraction of the window's samples where the flag is set
  Onsets,         ///< number of samples where the flag becomes set (the first one included)
};

/// A metric declared by a plant: `statistic` of its metric signal number `signal`.
struct PlantMetric {
  std::string name;
  std::string unit;
  std::string doc;
  Better better = Better::Neither;
  int signal = 0;  ///< index into Plant::metric_signal_names()
  Statistic statistic = Statistic::Mean;
};

struct Metrics {
  double max_abs_error = 0.0;      ///< max |e| of the tracked channel      [y]
  double t_max_abs_error_s = 0.0;  ///< when max |e| happened               [s]
  double rms_error = 0.0;          ///< sqrt(mean e²)                       [y]
  double mean_output = 0.0;        ///< mean y_0                            [y]
  double std_output = 0.0;         ///< standard deviation of y_0           [y]
  double min_output = 0.0;         ///< min y_0                             [y]
  double max_output = 0.0;         ///< max y_0                             [y]
  double max_abs_sigma = 0.0;      ///< max |σ| (sliding accuracy)          [σ]
  double rms_sigma = 0.0;          ///< sqrt(mean σ²)                       [σ]
  double max_abs_sigma_dot = 0.0;  ///< max |σ_k − σ_{k−1}| / h              [σ/s]
  /// Time from reach_from_s until |e| ≤ reach_band for the rest of the run (NaN: never) [s]
  double reaching_time_s = 0.0;
  double command_rms = 0.0;          ///< RMS of the controller command          [u]
  double command_peak = 0.0;         ///< max |command|                          [u]
  double command_tv_per_s = 0.0;     ///< Σ|Δcommand| / window length            [u/s]
  double chatter_frequency_hz = 0;   ///< clear spectral peak of e above chatter_min_hz [Hz]
                                     ///< (NaN: no peak clearly above the spectrum's floor)
  double effort_rms = 0.0;           ///< RMS of the plant input (after saturation)  [plant input]
  double effort_peak = 0.0;          ///< max |plant input|                      [plant input]
  double saturation_fraction = 0.0;  ///< fraction of window samples with the saturation active [1]
  double exceed_fraction = 0.0;      ///< fraction of window samples with |e| > exceed_band [1]
  double eval_duration_s = 0.0;      ///< length of the evaluation window        [s]
  double eval_samples = 0.0;         ///< samples in the window                  [1]
  /// The plant's declared metrics (Plant::metrics()), by name, in the plant's order.
  std::vector<std::string> plant_names;
  std::vector<double> plant_values;
  std::vector<Exceedance> exceedances;  ///< intervals with |e| > exceed_band (if exceed_band > 0)
  std::vector<std::string> aux_names;   ///< names of the plant's auxiliary signals below
  std::vector<double> aux_at_max;       ///< plant aux signals at t_max_abs_error_s
  std::vector<ProfileWindow> profile;   ///< error per window of profile_window_s (if > 0)

  /// The value of the metric `name`, generic or the plant's; NaN if this run has none so named.
  double value(std::string_view name) const;
};

/// A generic metric (every run has it).
struct MetricInfo {
  const char* name;
  const char* unit;  ///< "[y]" output unit, "[u]" command unit, "[plant input]", "s", "1", ...
  const char* doc;
  double Metrics::*member;
  Better better;
};

/// A metric of one run, generic or declared by its plant: what listings and tables need.
struct MetricDescription {
  std::string name, unit, doc;
  Better better = Better::Neither;
};

/// Every generic metric in output order: the one list that summary.json and docs use, before a
/// run's plant metrics.
const std::vector<MetricInfo>& metric_infos();
/// The generic metric called `name`, or nullptr.
const MetricInfo* find_metric(std::string_view name);
/// The names of metric_infos(), in the same order.
const std::vector<std::string>& metric_names();
/// "lower", "higher" or "neither" (for listings and summary.json).
const char* to_string(Better b);

}  // namespace vsclab
