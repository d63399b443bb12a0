#include "vsclab/core/metrics.h"

#include <limits>

namespace vsclab {

const std::vector<MetricInfo>& metric_infos() {
  using B = Better;
  static const std::vector<MetricInfo> infos = {
      {"max_abs_error", "[y]", "max |y_0 - r_0| of the true tracked output over the window",
       &Metrics::max_abs_error, B::Lower},
      {"t_max_abs_error_s", "s", "time at which max |y_0 - r_0| happened",
       &Metrics::t_max_abs_error_s, B::Neither},
      {"rms_error", "[y]", "root mean square of y_0 - r_0 over the window", &Metrics::rms_error,
       B::Lower},
      {"mean_output", "[y]", "mean of the tracked output y_0 over the window",
       &Metrics::mean_output, B::Neither},
      {"std_output", "[y]", "standard deviation of y_0 over the window", &Metrics::std_output,
       B::Lower},
      {"min_output", "[y]", "minimum of y_0 over the window", &Metrics::min_output, B::Neither},
      {"max_output", "[y]", "maximum of y_0 over the window", &Metrics::max_output, B::Neither},
      {"max_abs_sigma", "[sigma]",
       "max |sigma| over the window: the sliding accuracy (sigma of the controller slot's "
       "surface on the true output, every step)",
       &Metrics::max_abs_sigma, B::Lower},
      {"rms_sigma", "[sigma]", "root mean square of sigma over the window", &Metrics::rms_sigma,
       B::Lower},
      {"max_abs_sigma_dot", "[sigma]/s",
       "max |sigma_k - sigma_(k-1)| / h over consecutive steps of the window: the accuracy of "
       "sigma's derivative",
       &Metrics::max_abs_sigma_dot, B::Lower},
      {"reaching_time_s", "s",
       "time from reach_from_s (default: the first sample) after which |y_0 - r_0| <= reach_band "
       "until the end of the run (null: never)",
       &Metrics::reaching_time_s, B::Lower},
      {"command_rms", "[u]", "RMS of the controller command over the window", &Metrics::command_rms,
       B::Lower},
      {"command_peak", "[u]", "max |command| over the window", &Metrics::command_peak, B::Lower},
      {"command_tv_per_s", "[u]/s",
       "total variation of the command per second of window (chattering)",
       &Metrics::command_tv_per_s, B::Lower},
      {"chatter_frequency_hz", "Hz",
       "frequency of the largest peak of the spectrum of y_0 - r_0 over the window (mean removed, "
       "Hann window) at or above chatter_min_hz, if it stands clearly above the spectrum's floor "
       "(null: no chattering or limit cycle)",
       &Metrics::chatter_frequency_hz, B::Neither},
      {"effort_rms", "[plant input]", "RMS of the input applied to the plant (after saturation)",
       &Metrics::effort_rms, B::Lower},
      {"effort_peak", "[plant input]", "max |input applied to the plant|", &Metrics::effort_peak,
       B::Lower},
      {"saturation_fraction", "1", "fraction of window samples with the saturation active",
       &Metrics::saturation_fraction, B::Lower},
      {"exceed_fraction", "1", "fraction of window samples with |y_0 - r_0| > exceed_band",
       &Metrics::exceed_fraction, B::Lower},
      {"eval_duration_s", "s", "length of the evaluation window actually simulated",
       &Metrics::eval_duration_s, B::Neither},
      {"eval_samples", "1", "number of samples (integration steps) in the window",
       &Metrics::eval_samples, B::Neither},
  };
  return infos;
}

const MetricInfo* find_metric(std::string_view name) {
  for (const auto& m : metric_infos())
    if (name == m.name) return &m;
  return nullptr;
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& m : metric_infos()) v.emplace_back(m.name);
    return v;
  }();
  return names;
}

double Metrics::value(std::string_view name) const {
  if (const MetricInfo* info = find_metric(name)) return this->*(info->member);
  for (std::size_t i = 0; i < plant_names.size() && i < plant_values.size(); ++i)
    if (plant_names[i] == name) return plant_values[i];
  return std::numeric_limits<double>::quiet_NaN();
}

const char* to_string(Better b) {
  switch (b) {
    case Better::Lower:
      return "lower";
    case Better::Higher:
      return "higher";
    case Better::Neither:
      return "neither";
  }
  return "?";
}

}  // namespace vsclab
