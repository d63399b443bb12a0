#pragma once
/// \file asymmetric_relay.h
/// The exact asymmetric orbit of a relay whose command needs a bias (LinearPart::command_bias,
/// δ ≠ 0): Boiko's LPRS for asymmetric oscillations (I. Boiko, "Discontinuous Control Systems",
/// Birkhäuser 2009, ch. 3) computed directly from the state space, as lprs.h does for the
/// symmetric one (docs/chattering.md, section 5).
///
/// About the chain's equilibrium with σ = 0 (the centre, where the command is u0 + δ) the relay
/// u = u0 ± c acts as the two levels c1 = c − δ and c2 = −c − δ. An orbit holds c1 for θ1, then
/// c2 for θ2; with E_i = e^{Aθ_i}, Γ_i = ∫₀^{θ_i} e^{As} ds B, periodicity gives
///
///   (I − E2 E1) x0 = E2 Γ1 c1 + Γ2 c2,
///
/// and the two switching conditions (the relay decides τ before each switch, hysteresis b)
///
///   σ(θ1 − τ) = b,   σ(θ1 + θ2 − τ) = −b
///
/// are solved for (θ1, θ2) by a damped Newton's method (finite-difference Jacobian), continued
/// in ten steps of the bias from the symmetric orbit (θ1 = θ2 = π/ω at δ = 0). The orbit's σ
/// need not have a zero mean.
///
/// Its orbital stability (docs/chattering.md, section 5): the relay's symmetry no longer maps
/// one half-period onto the other, so the Poincaré map is the period's, composed of the two
/// unequal halves. With x₊ the state where σ rises through b (the relay decides c2; the field
/// there f₊ = A x₊ + B c1) and x₋ where it falls through −b (decides c1; f₋ = A x₋ + B c2), as
/// in relay_stability.h each half is the flow's e^{Aθ} followed by the switching-time
/// correction, and the period's map has the Jacobian
///
///   M = (I − f₊ C / (C f₊)) e^{Aθ1} (I − f₋ C / (C f₋)) e^{Aθ2},
///
/// ρ = max |μ(M)| (stable if < 1), growth rate ln ρ / (θ1 + θ2) per second. At δ = 0 it is the
/// square of the symmetric half-period map's Jacobian.

#include <Eigen/Core>
#include <optional>

#include "vsclab/core/analysis/linear_part.h"

namespace vsclab::analysis {

struct AsymmetricRelayOscillation {
  double high_s = 0.0;  ///< θ1: the time at u0 + c [s]
  double low_s = 0.0;   ///< θ2: the time at u0 − c [s]
  double omega_rad_s = 0.0;
  double frequency_hz = 0.0;
  double sigma_amplitude = 0.0;    ///< half σ's peak-to-peak over the orbit
  double sigma_mean = 0.0;         ///< σ's mean over the orbit
  Eigen::MatrixXd jacobian;        ///< M: the period's Poincaré map at x₊ (see the file comment)
  Eigen::VectorXd section_state;   ///< x₊: the state where σ rises through b
  double spectral_radius = 0.0;    ///< ρ = max |μ(M)|
  double growth_rate_per_s = 0.0;  ///< ln ρ / (θ1 + θ2) [1/s]
  bool orbitally_stable = false;   ///< ρ < 1
};

/// The asymmetric orbit near the symmetric one of frequency `omega_guess` for the relay level
/// c > 0, the bias δ = lp.command_bias (|δ| < c), the delay τ = lp.delay_s and hysteresis b;
/// nullopt when Newton's method does not converge, a half-time falls below τ, or I − E2 E1 is
/// singular (an integrator in the chain, where δ = 0 anyway).
std::optional<AsymmetricRelayOscillation> asymmetric_relay_orbit(const LinearPart& lp, double c,
                                                                 double omega_guess,
                                                                 double hysteresis = 0.0);

}  // namespace vsclab::analysis
