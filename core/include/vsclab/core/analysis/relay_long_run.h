#pragma once
/// \file relay_long_run.h
/// A long run of the relay loop with the delay, from its orbit perturbed: the nonlinear check
/// of the verdict of the half-period Poincaré map (relay_stability.h; docs/chattering.md,
/// section 4, "The long-run check").
///
/// The loop is the LPRS's: ẋ = A x + B u(t − τ), σ = C x, u = ±c switched when σ crosses ±b,
/// with the switching instants continuous in time (not locked to samples, as the simulated
/// sampled relay's are). From the section state x* of the orbit moved by ε |x*| along the
/// slowest multiplier's eigenvector of the map (the direction ρ is about), it is run
/// half-period after half-period, exactly: the state propagated by matrix exponentials, each
/// switching instant found by marching σ in steps of θ/64 and Newton's method on the step in
/// which σ crosses. After every half-period the state on the section (mirrored) is compared
/// with x*. The run lasts until the linearised map would have changed the perturbation by
/// e^{±6} (6/|ln ρ / θ| seconds), at least 20 half-periods and at most `max_duration_s`; it
/// stops early when the deviation exceeds 1 (|x − x*| ≥ |x*|: the orbit is left) or σ stops
/// switching. The orbit stays when the deviation at the end is below the initial one.

#include <limits>
#include <vector>

#include "vsclab/core/linearize.h"

namespace vsclab::analysis {

struct RelayLongRunOptions {
  double perturbation = 1e-3;     ///< ε: the start x* + ε |x*| v, v the slowest direction
  double max_duration_s = 600.0;  ///< at most this long [s]
};

struct RelayLongRun {
  double duration_s = 0.0;         ///< simulated time [s]
  double initial_deviation = 0.0;  ///< |x₀ − x*| / |x*| (ε)
  double final_deviation = 0.0;    ///< the same on the last section crossing
  double largest_deviation = 0.0;  ///< the largest on the way
  /// The first time the deviation exceeded 10 ε [s]; NaN if it never did.
  double left_after_s = std::numeric_limits<double>::quiet_NaN();
  bool stays = false;  ///< final_deviation < initial_deviation, and σ kept switching
  /// The deviation on the section against the time, at most about 1000 points (for figures).
  std::vector<double> trace_t_s, trace_deviation;
};

/// The long run of the orbit of frequency ω (a root of the LPRS frequency equation) of the
/// relay level c > 0 with the delay τ and hysteresis b on the SISO `to_sigma` (D = 0), whose
/// half-period map has the growth rate `growth_rate_per_s` (relay_stability.h). Throws
/// ConfigError as relay_orbit_stability() does.
RelayLongRun relay_long_run(const StateSpace& to_sigma, double omega_rad_s, double relay_level,
                            double delay_s, double hysteresis, double growth_rate_per_s,
                            const RelayLongRunOptions& options = {});

}  // namespace vsclab::analysis
