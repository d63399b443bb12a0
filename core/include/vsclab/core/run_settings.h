#pragma once
/// \file run_settings.h
/// The settings of one run: the time grid, the stepper, the reference, what the metrics look at
/// and what is recorded. The keys of a `[[run]]` or `[defaults]` table of a study file that are
/// not component tables (docs/study-files.md); `vsclab describe run` lists them from schema().

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "vsclab/core/params.h"

namespace vsclab {

/// Names accepted for RunSettings::stepper.
const std::vector<std::string>& stepper_names();

/// The settings of one run (a `[run]` table of a study file minus its components).
struct RunSettings {
  double t0_s = 0.0;            ///< start time [s]
  double t_end_s = 10.0;        ///< end time [s]
  double step_s = 1e-4;         ///< integration step h [s]
  std::string stepper = "rk4";  ///< euler | midpoint | rk4
  double reference = 0.0;       ///< constant reference r [y]
  double t_eval_start_s = 0.0;  ///< start of the evaluation window [s]
  double reach_band = 0.0;      ///< |e| band for reaching_time_s [y]; 0: 2 % of |r(t0)| (1e-3 if 0)
  /// reaching_time_s counts from here [s]; -inf (the default): from the first sample, t0_s.
  double reach_from_s = -std::numeric_limits<double>::infinity();
  double exceed_band = 0.0;       ///< |e| band for exceedances [y]; 0: not analysed
  double profile_window_s = 0.0;  ///< window of the error profile (max |e| per window) [s]; 0: none
  double chatter_min_hz = 5.0;    ///< lowest frequency considered by chatter_frequency_hz [Hz]
  double divergence_limit = 1e9;  ///< a state with |x| above this stops the run as exploding
  std::int64_t decimation = 1;    ///< record every n-th step (the last step is always recorded)
  double record_period_s =
      0.0;  ///< if > 0: record every record_period_s instead (a multiple of step_s)
  bool record_states = false;  ///< record every continuous state and the controller memory
  bool record_aux = true;      ///< add the plant's auxiliary signals
  static const ParamSchema<RunSettings>& schema();
};

}  // namespace vsclab
