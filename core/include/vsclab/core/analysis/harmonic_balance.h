#pragma once
/// \file harmonic_balance.h
/// The describing-function prediction of chattering: every solution (ω, a) in a frequency band
/// of the harmonic balance
///
///   W(jω) N(a, ω) = −1,
///
/// W the loop's linear part (linear_part.h, with the hold's delay), N the law's describing
/// function (describing_function.h). σ ≈ a sin ωt is then a self-sustained oscillation whose
/// first harmonic goes round the loop unchanged. Solved as: for each ω of the grid, the a with
/// |W(jω) N(a, ω)| = 1 (bisection in log a, |N| non-increasing in a), then the zeros in ω of
/// the phase residual arg(−W N), refined by bisection.
///
/// Beside each solution:
///  - the amplitudes of the first harmonic through the blocks: the command |N| a, the plant
///    input |G_u(jω)| |N| a and each plant output |G_yi(jω)| |N| a;
///  - the orbit's stability by Loeb's criterion. With F(a, ω) = 1 + W(jω) N(a, ω) = U + jV,
///    a perturbed orbit a e^{ξt} sin ωt satisfies F(a, ω − jξ) ≈ 0; to first order
///    ξ = Im(F_a / F_ω) δa, so a larger amplitude decays (the orbit is stable) when
///      U_a V_ω − U_ω V_a > 0;
///  - the filtering check |W(j3ω)| / |W(jω)|: the third harmonic of a symmetric switching law
///    (a square wave has b3 = b1/3) against the first, after the linear part. The first-harmonic
///    hypothesis is believed where it is ≤ 0.1 (FilteringCheck::kLimit).

#include <optional>
#include <vector>

#include "vsclab/core/analysis/frequency_band.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/sampled_shooting.h"
#include "vsclab/core/describing_function.h"

namespace vsclab::analysis {

/// The filtering check of one predicted orbit.
struct FilteringCheck {
  static constexpr double kLimit = 0.1;  ///< |W(j3ω)| / |W(jω)| at or below it: passes
  double ratio = 0.0;                    ///< |W(j3ω)| / |W(jω)|
  bool passes = false;                   ///< ratio ≤ kLimit
};

/// One solution of the harmonic balance.
struct Oscillation {
  double omega_rad_s = 0.0;
  double frequency_hz = 0.0;
  double sigma_amplitude = 0.0;           ///< a [σ unit]
  double command_amplitude = 0.0;         ///< |N| a [command unit]
  double plant_input_amplitude = 0.0;     ///< first harmonic of the applied plant input
  std::vector<double> output_amplitudes;  ///< first harmonic of each plant output
  double loeb = 0.0;                      ///< U_a V_ω − U_ω V_a, scaled by a ω (dimensionless)
  bool stable = false;                    ///< loeb > 0
  FilteringCheck filtering;
  /// For a law other than the relay: the periodic orbit of the sampled loop that shooting from
  /// this solution settles on, with its monodromy (sampled_shooting.h); nullopt when not
  /// searched or not found. It may be another orbit (compare the frequencies).
  std::optional<SampledShooting> shooting;
};

struct HarmonicBalanceOptions {
  FrequencyBand band;
  double a_min = 1e-12, a_max = 1e12;  ///< the amplitudes of σ searched
};

/// Every solution in the band, in increasing ω.
std::vector<Oscillation> harmonic_balance(const LinearPart& lp, const DescribingFunction& df,
                                          const HarmonicBalanceOptions& options = {});

/// The filtering check at ω.
FilteringCheck filtering_check(const LinearPart& lp, double omega_rad_s);

}  // namespace vsclab::analysis
