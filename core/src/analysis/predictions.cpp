#include "vsclab/core/analysis/predictions.h"

#include <cmath>

#include "vsclab/core/error.h"

namespace vsclab::analysis {

Predictions analyse(const ClosedLoop& loop, const RunSettings& settings,
                    const AnalysisOptions& options) {
  if (!loop.controller) throw ConfigError("analysis: the loop has no controller");
  const Controller& law = *loop.controller;
  if (law.input() != ControllerInput::SlidingVariable)
    throw ConfigError("controller (" + law.type_name() +
                      "): acts on the measurement, not on a sliding variable; the chattering "
                      "analysis needs a law on sigma");
  auto df = law.describing_function();
  if (!df)
    throw ConfigError("controller (" + law.type_name() +
                      "): declares no describing function (Controller::describing_function); "
                      "the chattering analysis needs one");
  Predictions p{linear_part(loop, settings, options.linear), std::move(*df), {}, {}, {}, false, {}};
  p.harmonic_balance = harmonic_balance(p.linear, p.describing_function, options.balance);
  if (const double c = p.describing_function.relay_level; c > 0.0) {
    p.lprs = lprs_roots(p.linear, c, options.lprs);
    if (asymmetric(p.linear, c))
      for (RelayOscillation& o : p.lprs)
        o.asymmetric = asymmetric_relay_orbit(p.linear, c, o.omega_rad_s, options.lprs.hysteresis);
    if (options.long_run && !asymmetric(p.linear, c))
      for (RelayOscillation& o : p.lprs)
        if (o.switching_consistent && std::isfinite(o.spectral_radius))
          o.long_run = relay_long_run(
              p.linear.to_sigma, o.omega_rad_s, c, options.lprs.delay_s.value_or(p.linear.delay_s),
              options.lprs.hysteresis, o.growth_rate_per_s, options.long_run_options);
  }
  if (options.sampled && options.shooting && law.num_states() == 0 &&
      p.describing_function.relay_level == 0.0 && p.linear.relative_degree > 0) {
    p.shot = true;
    for (Oscillation& o : p.harmonic_balance)
      o.shooting = shoot_sampled_orbit(p.linear, law, p.describing_function.offset, o.omega_rad_s,
                                       o.sigma_amplitude, options.shooting_options);
  }
  if (options.sampled && law.num_states() == 0)
    p.sampled = sampled_orbits(p.linear, law, p.describing_function.offset, options.sampled_orbit);
  screen(p);
  return p;
}

Predictions analyse(const Simulator& simulator, const AnalysisOptions& options) {
  return analyse(simulator.loop(), simulator.settings(), options);
}

}  // namespace vsclab::analysis
