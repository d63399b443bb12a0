#pragma once
/// \file counter_random.h
/// Counter-based random numbers: a value is a pure function of (seed, stream, index), with no
/// generator state, so a sensor's noise, a noise source and a sweep's draws are the same on
/// every thread and in every order of evaluation.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace vsclab {

/// Uniform in [0, 1): 53 bits of a SplitMix64 hash of (seed, stream, index).
double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

/// A standard normal variate from two independent uniforms in [0, 1) (Box–Muller):
/// √(−2 ln(1 − u1)) cos(2π u2); 1 − u1 is in (0, 1], so the logarithm is finite.
inline double box_muller(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace vsclab
