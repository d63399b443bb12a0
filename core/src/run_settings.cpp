#include "vsclab/core/run_settings.h"

namespace vsclab {

const std::vector<std::string>& stepper_names() {
  static const std::vector<std::string> names = {"euler", "midpoint", "rk4"};
  return names;
}

const ParamSchema<RunSettings>& RunSettings::schema() {
  static const auto s =
      ParamSchema<RunSettings>("run")
          .real("t0_s", &RunSettings::t0_s, "s", Range::any(), "start time")
          .real("t_end_s", &RunSettings::t_end_s, "s", Range::any(), "end time, > t0_s")
          .real("step_s", &RunSettings::step_s, "s", Range::positive(), "fixed integration step h")
          .choice("stepper", &RunSettings::stepper, stepper_names(),
                  "Boost.Odeint fixed-step stepper")
          .real("reference", &RunSettings::reference, "output unit", Range::any(),
                "constant reference r")
          .real("t_eval_start_s", &RunSettings::t_eval_start_s, "s", Range::any(),
                "start of the evaluation window for the metrics, in [t0_s, t_end_s)")
          .real("reach_band", &RunSettings::reach_band, "output unit", Range::non_negative(),
                "|y - r| band that defines the reaching time; 0: 2 % of |r(t0)| of the tracked "
                "channel (1e-3 if it is 0)")
          .real("reach_from_s", &RunSettings::reach_from_s, "s", Range::any().with_infinite(),
                "reaching_time_s is the time from here until |y - r| stays within reach_band; "
                "-inf (the default): from the first sample, t0_s")
          .real("exceed_band", &RunSettings::exceed_band, "output unit", Range::non_negative(),
                "|y - r| band whose exceedances are listed in the summary; 0: none")
          .real("profile_window_s", &RunSettings::profile_window_s, "s", Range::non_negative(),
                "window length of the error profile (max |y - r| per window, with the plant's aux "
                "signals); 0: none")
          .real(
              "chatter_min_hz", &RunSettings::chatter_min_hz, "Hz", Range::non_negative(),
              "chatter_frequency_hz looks for the largest spectral peak of y - r at or above "
              "this frequency "
              "(default 5 Hz: above a slow disturbance band; set it above the plant's own motion)")
          .real("divergence_limit", &RunSettings::divergence_limit, "state unit", Range::positive(),
                "a state whose magnitude exceeds this stops the run as diverged")
          .integer("decimation", &RunSettings::decimation, "-", Range::at_least(1),
                   "record every n-th integration step to the CSV")
          .real("record_period_s", &RunSettings::record_period_s, "s", Range::non_negative(),
                "record every record_period_s (a multiple of step_s) instead of every "
                "decimation-th step; 0: use decimation")
          .flag("record_states", &RunSettings::record_states,
                "record every continuous state (columns <block>.<state>) and the controller "
                "memory, its "
                "discrete state (memory.<name>)")
          .flag("record_aux", &RunSettings::record_aux, "record the plant's auxiliary signals");
  return s;
}

}  // namespace vsclab
