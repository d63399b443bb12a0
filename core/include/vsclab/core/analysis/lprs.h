#pragma once
/// \file lprs.h
/// The exact symmetric oscillation of a relay loop: Boiko's locus of a perturbed relay system
/// (LPRS; I. Boiko, "Discontinuous Control Systems: Frequency-Domain Analysis and Design",
/// Birkhäuser 2009, ch. 2–3), from the state space (A, B, C) of the linear part to σ.
///
/// The loop: ẋ = A x + B u(t − τ), σ = C x, u = −c sgn σ with hysteresis b (u switches to +c
/// when σ falls to −b, to −c when σ rises to +b), τ the delay (default the hold's T/2,
/// linear_part.h). A symmetric orbit of frequency ω, half-period θ = π/ω, has the command
/// u = +c on (0, θ) and −c on (θ, 2θ); over the half-period
///
///   x(t) = e^{At} x0 + Γ(t) c,   Γ(t) = ∫₀ᵗ e^{As} ds B,
///
/// and the symmetry x(θ) = −x0 gives x0 = −(I + e^{Aθ})⁻¹ Γ(θ) c (I + e^{Aθ} is invertible for
/// a plant with integrators too: their eigenvalue 1 of e^{Aθ} becomes 2). Both are exact,
/// computed with one matrix exponential of the block matrix [[A, B], [0, 0]] θ. The command
/// switches at θ because σ reached +b at θ − τ, so ω is a root of
///
///   σ(θ − τ) = C x(θ − τ) = b      ⇔      Im J(ω) = −π b / (4c),
///
/// Boiko's frequency equation, since Im J(ω) = (π/(4c)) σ at the instant the relay switches
/// to +c (σ(−τ) = −σ(θ − τ) by the symmetry). The amplitude of σ is then max |σ(t)| over the
/// orbit (exact, on a grid of `waveform_points` per half-period), and likewise the amplitudes
/// of the plant input and outputs (half their peak-to-peak: about their mean, 0 here). Each
/// root is checked: σ must stay below b between the two switching conditions, or the relay
/// would switch earlier; a root that fails is no orbit of the relay and is not returned.
///
/// lprs_point() gives J(ω) itself in Boiko's closed form for invertible A:
///   Re J = −½ C [A⁻¹ + (2π/ω)(I − e^{2πA/ω})⁻¹ e^{(π/ω − τ)A}] B,
///   Im J = (π/4) C (I + e^{πA/ω})⁻¹ (I + e^{πA/ω} − 2 e^{(π/ω − τ)A}) A⁻¹ B;
/// for a singular A (an integrating plant) Im J from the orbit and Re J NaN.

#include <complex>
#include <limits>
#include <optional>
#include <vector>

#include "vsclab/core/analysis/asymmetric_relay.h"
#include "vsclab/core/analysis/frequency_band.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/relay_long_run.h"

namespace vsclab::analysis {

struct LprsOptions {
  FrequencyBand band;
  double hysteresis = 0.0;        ///< b ≥ 0 [σ unit]
  std::optional<double> delay_s;  ///< τ; default: LinearPart::delay_s (the hold's T/2)
  int waveform_points = 4096;     ///< grid of the half-period for the amplitudes
};

/// One symmetric orbit of the relay loop.
struct RelayOscillation {
  double omega_rad_s = 0.0;
  double frequency_hz = 0.0;
  double sigma_amplitude = 0.0;           ///< max |σ(t)|
  double command_amplitude = 0.0;         ///< c (a square wave ±c about the offset)
  double plant_input_amplitude = 0.0;     ///< max |plant input − offset|
  std::vector<double> output_amplitudes;  ///< max |y_i(t) − ȳ_i| of each plant output
  /// σ stays below b between the two switching conditions (else the relay switches earlier).
  bool switching_consistent = true;
  /// The orbit's stability from its half-period Poincaré map (relay_stability.h): ρ of the
  /// map's Jacobian, the slowest multiplier's growth rate ln ρ / θ [1/s], stable if ρ < 1. NaN
  /// (and not stable) where the map is not defined (τ ≥ θ, a tangential crossing).
  double spectral_radius = std::numeric_limits<double>::quiet_NaN();
  double growth_rate_per_s = std::numeric_limits<double>::quiet_NaN();
  bool orbitally_stable = false;
  /// With a biased command (asymmetric(), linear_part.h): the exact asymmetric orbit near this
  /// one (asymmetric_relay.h); nullopt when the loop is symmetric or none was found.
  std::optional<AsymmetricRelayOscillation> asymmetric;
  /// The long run of the loop with the delay from this orbit perturbed (relay_long_run.h):
  /// whether it stays, the nonlinear check of the verdict of ρ; nullopt unless asked for
  /// (AnalysisOptions::long_run) or where ρ is not defined.
  std::optional<RelayLongRun> long_run;
};

/// J(ω) of σ (the SISO `ss`, D = 0) with the delay τ (see the file comment).
std::complex<double> lprs_point(const StateSpace& ss, double omega_rad_s, double delay_s = 0.0);

/// Every orbit (a consistent root of the frequency equation) in the band for the relay level
/// c > 0, in increasing ω. Throws ConfigError for c ≤ 0, b < 0, or a σ of relative degree 0 (an
/// algebraic loop through the relay).
std::vector<RelayOscillation> lprs(const LinearPart& lp, double relay_level,
                                   const LprsOptions& options = {});

/// Every root of the frequency equation in the band, consistent or not
/// (RelayOscillation::switching_consistent), as lprs() finds them before its check; for the
/// list of dropped orbits (screening.h).
std::vector<RelayOscillation> lprs_roots(const LinearPart& lp, double relay_level,
                                         const LprsOptions& options = {});

}  // namespace vsclab::analysis
