#pragma once
/// \file sampled_orbit.h
/// The exact symmetric orbits of the sampled loop: the law itself (its sample(), with its
/// memory) against the linear part discretised exactly under its zero-order hold, T the
/// controller's period. Where the harmonic balance and the LPRS model the hold by a delay
/// T/2, this is exact when the orbit has only a few samples per period: the chattering that the
/// sampling alone creates (the paper's Test 1, where the actuator is ideal).
///
/// With d_k = u_k − u0 the command about the law's offset, held on [kT, (k+1)T),
///
///   x_{k+1} = Φ x_k + Γ d_k,   Φ = e^{AT},   Γ = ∫₀ᵀ e^{As} ds B,   σ_k = C x_k
///
/// (σ measured at t_k before the new command acts, as the simulator does; D = 0). A symmetric
/// orbit of half-period N samples has d_{k+N} = −d_k and x_{k+N} = −x_k, so
///
///   x_0 = −(I + Φ^N)⁻¹ Σ_{j<N} Φ^{N−1−j} Γ d_j,
///
/// invertible with integrators (their eigenvalue 1 of Φ^N gives 2). For each N from 1 to
/// max_half_period the search starts from the law's response to a sampled sine of half-period
/// N, computes the orbit's σ_k, runs the law on the periodic σ_k for `settle_periods` and one
/// more period, and takes its output there as the next pattern d. An orbit is a fixed point:
/// the law reproduces d (to 1e-9 of its size, i.e. exactly for a law of a few output levels
/// such as the relay, the 2-VSC and twisting). The iteration stops when the law returns d
/// shifted in time (the pattern would only rotate), after `iterations`, or when the law's
/// output is not antisymmetric. Its frequency is π/(N T); its amplitudes are max |·| over the
/// continuous orbit (`substeps` points per sample interval).

#include <vector>

#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/radius_verdict.h"
#include "vsclab/core/controller.h"

namespace vsclab::analysis {

struct SampledOrbitOptions {
  int max_half_period = 400;  ///< the largest N searched [samples]
  int iterations = 20;        ///< fixed-point iterations per N
  int settle_periods = 3;     ///< periods the law runs before its output is read
  int substeps = 16;          ///< points per sample interval for the amplitudes
};

/// One exact symmetric orbit of the sampled loop.
struct SampledOrbit {
  int half_period_samples = 0;  ///< N
  double omega_rad_s = 0.0;     ///< π / (N T)
  double frequency_hz = 0.0;
  double sigma_amplitude = 0.0;         ///< max |σ(t)| of the continuous orbit
  double sigma_sample_amplitude = 0.0;  ///< max |σ_k| at the samples
  double command_amplitude = 0.0;       ///< max |d_k|
  double plant_input_amplitude = 0.0;
  std::vector<double> output_amplitudes;
  std::vector<double> command;  ///< d_0 … d_{2N−1}: one period of the command about u0
  /// ρ(Φ). For a law of a few output levels whose pattern has a margin, a small perturbation
  /// evolves as Φ^k δx: it decays when ρ < 1; at ρ = 1 (an integrator in W) it persists, and the
  /// pattern slips now and then, a slow modulation of the orbit.
  double spectral_radius = 0.0;
  bool stable = false;   ///< ρ < 1 − kNeutralBand (radius_verdict.h)
  bool neutral = false;  ///< |ρ − 1| ≤ kNeutralBand: neutral, not stable
};

/// Every orbit with N ≤ max_half_period, in decreasing frequency. `law` is the loop's
/// controller, acting on σ without continuous states; `offset` its u0. Throws ConfigError
/// otherwise, or for σ of relative degree 0.
std::vector<SampledOrbit> sampled_orbits(const LinearPart& lp, const Controller& law, double offset,
                                         const SampledOrbitOptions& options = {});

}  // namespace vsclab::analysis
