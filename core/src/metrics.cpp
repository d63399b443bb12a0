#include "vsclab/core/metrics.h"

namespace vsclab {

const std::vector<MetricInfo>& metric_infos() {
  static const std::vector<MetricInfo> infos = {
      {"max_abs_error", "[y]", "max |y - r| of the true output over the window",
       &Metrics::max_abs_error},
      {"t_max_abs_error_s", "s", "time at which max |y - r| happened", &Metrics::t_max_abs_error_s},
      {"rms_error", "[y]", "root mean square of y - r over the window", &Metrics::rms_error},
      {"mean_force", "[y]", "mean of y over the window (F_m)", &Metrics::mean_force},
      {"std_force", "[y]", "standard deviation of y over the window (sigma)", &Metrics::std_force},
      {"min_force", "[y]", "minimum of y over the window", &Metrics::min_force},
      {"max_force", "[y]", "maximum of y over the window", &Metrics::max_force},
      {"stat_min_force", "[y]", "statistical minimum F_m - 3 sigma (EN 50367 style)",
       &Metrics::stat_min_force},
      {"stat_max_force", "[y]", "statistical maximum F_m + 3 sigma (EN 50367 style)",
       &Metrics::stat_max_force},
      {"contact_loss_fraction", "1", "fraction of window samples with the contact lost",
       &Metrics::contact_loss_fraction},
      {"contact_loss_events", "1", "number of contact losses starting in the window",
       &Metrics::contact_loss_events},
      {"reaching_time_s", "s",
       "time from t0_s after which |y - r| <= reach_band until the end of the run (null: never)",
       &Metrics::reaching_time_s},
      {"command_rms", "[u]", "RMS of the controller command over the window",
       &Metrics::command_rms},
      {"command_peak", "[u]", "max |command| over the window", &Metrics::command_peak},
      {"command_tv_per_s", "[u]/s",
       "total variation of the command per second of window (chattering)",
       &Metrics::command_tv_per_s},
      {"chatter_frequency_hz", "Hz",
       "frequency of the largest peak of the spectrum of y - r over the window (mean removed, Hann "
       "window) "
       "at or above chatter_min_hz: the chattering or limit-cycle frequency",
       &Metrics::chatter_frequency_hz},
      {"effort_rms", "[plant input]", "RMS of the force applied to the plant (after saturation)",
       &Metrics::effort_rms},
      {"effort_peak", "[plant input]", "max |force applied to the plant|", &Metrics::effort_peak},
      {"saturation_fraction", "1", "fraction of window samples with the saturation active",
       &Metrics::saturation_fraction},
      {"exceed_fraction", "1", "fraction of window samples with |y - r| > exceed_band",
       &Metrics::exceed_fraction},
      {"eval_duration_s", "s", "length of the evaluation window actually simulated",
       &Metrics::eval_duration_s},
      {"eval_samples", "1", "number of samples (integration steps) in the window",
       &Metrics::eval_samples},
  };
  return infos;
}

const MetricInfo* find_metric(const std::string& name) {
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

}  // namespace vsclab
