#pragma once
/// \file analysis_config.h
/// The `[analysis]` table of a study file, read by `vsclab analyze` (analyze_command.h) and by
/// `vsclab run` for its report's predictions (report_predictions.h): which runs to analyse and
/// the options of the predictions
/// (core/analysis/predictions.h). Every key is optional:
///
///   [analysis]
///   runs = ["smc1_frozen"]       # runs of the study (default: every run whose law has a
///   sweeps = ["omega_n"]         #   describing function); and the cases of these sweeps
///   omega_min_rad_s = 1.0        # the band searched (default: π/T · 1e-6 … π/T, T the
///   omega_max_rad_s = 2e4        #   controller's sample period)
///   points = 2000                # its log grid
///   sampled_orbits = true        # search the exact orbits of the sampled loop
///   max_half_period = 400        # the largest half-period searched [samples]
///   bode_points = 400            # W(jω) written per run on this many points (0: none)
///   shooting = true              # the monodromy of a non-relay law's sampled orbit
///                                #   (sampled_shooting.h), beside each harmonic-balance row
///   long_run = false             # each relay orbit's long-run check (relay_long_run.h)
///
/// Errors name file:line:col, the key, the value and the rule. `vsclab analyze --set
/// analysis.KEY=VALUE` sets a key (e.g. `--set analysis.max_half_period=800`).

#include <string>
#include <vector>

#include "vsclab/core/analysis/predictions.h"
#include "vsclab/studies/study_config.h"

namespace vsclab {

struct AnalysisConfig {
  /// The runs named by `runs` and `sweeps` (indices into Study::runs, study order); empty when
  /// neither is given: then every run whose law has a describing function.
  std::vector<std::size_t> runs;
  bool runs_given = false;
  analysis::AnalysisOptions options;
  int bode_points = 400;
  std::string location;  ///< of the [analysis] table, or the file when there is none
};

/// Reads `[analysis]` of the study file `file` whose loaded study is `ps`, with the overrides
/// `sets` (each "analysis.KEY=VALUE", `vsclab analyze --set`: it replaces KEY, and an error in
/// it names the option). Throws ConfigError.
AnalysisConfig read_analysis_config(const std::string& file, const PreparedStudy& ps,
                                    const std::vector<std::string>& sets = {});

/// Whether a `--set` override is one of [analysis] ("analysis.KEY=VALUE").
inline bool is_analysis_set(const std::string& set) { return set.rfind("analysis.", 0) == 0; }

}  // namespace vsclab
