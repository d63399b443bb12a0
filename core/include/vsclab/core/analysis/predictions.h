#pragma once
/// \file predictions.h
/// The predicted chattering of one run, as a study asks for it per run: the loop's linear part
/// (linear_part.h), the law's describing function, and the three predictions of the orbit —
/// the harmonic balance (harmonic_balance.h: every law with a describing function), the LPRS
/// (lprs.h: the exact orbit of the relay under the hold's delay; only for a relay) and the
/// exact orbits of the sampled loop (sampled_orbit.h: the law itself under the exact hold; for
/// laws on σ without continuous states).
///
/// \code
///   const Simulator sim(loop, settings);
///   const analysis::Predictions p = analysis::analyse(sim);
///   for (const auto& o : p.harmonic_balance) fmt::print("{} Hz, a = {}\n", o.frequency_hz,
///                                                       o.sigma_amplitude);
/// \endcode

#include <vector>

#include "vsclab/core/analysis/harmonic_balance.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/lprs.h"
#include "vsclab/core/analysis/sampled_orbit.h"
#include "vsclab/core/analysis/screening.h"
#include "vsclab/core/describing_function.h"
#include "vsclab/core/simulator.h"

namespace vsclab::analysis {

struct AnalysisOptions {
  LinearPartOptions linear;
  HarmonicBalanceOptions balance;
  LprsOptions lprs;
  bool sampled = true;  ///< search the exact sampled orbits (sampled_orbit.h)
  SampledOrbitOptions sampled_orbit;
  /// shoot the sampled loop's periodic orbit from each harmonic-balance solution of a law other
  /// than the relay (sampled_shooting.h; with `sampled`)
  bool shooting = true;
  ShootingOptions shooting_options;
  /// run each relay orbit's long-run check (relay_long_run.h: RelayOscillation::long_run)
  bool long_run = false;
  RelayLongRunOptions long_run_options;
};

struct Predictions {
  LinearPart linear;
  DescribingFunction describing_function;
  std::vector<Oscillation> harmonic_balance;
  std::vector<RelayOscillation> lprs;  ///< empty unless the law is a relay
  std::vector<SampledOrbit> sampled;   ///< empty when not searched
  bool shot = false;  ///< the harmonic-balance solutions were shot (Oscillation::shooting)
  /// Orbits found but not predictions (screening.h), with the reason; not in the lists above.
  std::vector<DroppedOrbit> dropped;
};

/// The predictions for `loop` run with `settings`, screened (screening.h). Throws ConfigError for a
/// law that acts on the measurement or declares no describing function, and as linear_part() does.
Predictions analyse(const ClosedLoop& loop, const RunSettings& settings,
                    const AnalysisOptions& options = {});

/// The same for the simulator's loop and settings.
Predictions analyse(const Simulator& simulator, const AnalysisOptions& options = {});

}  // namespace vsclab::analysis
