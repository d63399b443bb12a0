#pragma once
/// \file radius_verdict.h
/// What a sampled loop's spectral radius ρ (the largest modulus of its multipliers: of the
/// monodromy M of a shot orbit, sampled_shooting.h, or of Φ for the sampled orbits,
/// sampled_orbit.h) says of a perturbation: it decays (stable, ρ < 1 − kNeutralBand), or it
/// neither decays nor grows to first order (neutral, |ρ − 1| ≤ kNeutralBand). A multiplier 1 comes
/// from an integrator in W or a law that integrates a sgn; it is 1 up to rounding (10⁻¹⁵ here),
/// and a band far wider than that keeps the rounding from deciding the verdict.

#include <cmath>

namespace vsclab::analysis {

inline constexpr double kNeutralBand = 1e-6;

struct RadiusVerdict {
  bool stable = false;   ///< ρ < 1 − kNeutralBand
  bool neutral = false;  ///< |ρ − 1| ≤ kNeutralBand
};

inline RadiusVerdict radius_verdict(double rho) {
  return {rho < 1.0 - kNeutralBand, std::fabs(rho - 1.0) <= kNeutralBand};
}

}  // namespace vsclab::analysis
