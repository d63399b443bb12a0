#pragma once
/// \file counter_random.h
/// Counter-based random numbers: a value is a pure function of (seed, stream, index), with no
/// generator state, so a sensor's noise, a noise source and a sweep's draws are the same on
/// every thread and in every order of evaluation.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace vsclab {

/// SplitMix64's output function (Steele, Lea and Flood 2014): a bijective 64-bit hash.
inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The key of stream `stream` of `seed`: counter_uniform(seed, stream, j) is
/// counter_uniform_keyed(counter_key(seed, stream), j), so that a caller drawing many indices of
/// one stream hashes its seed and stream once.
inline std::uint64_t counter_key(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ stream);
}

/// Uniform in [0, 1) from a stream's key: 53 bits of splitmix64(key ^ index).
inline double counter_uniform_keyed(std::uint64_t key, std::uint64_t index) {
  return static_cast<double>(splitmix64(key ^ index) >> 11) * 0x1.0p-53;
}

/// Uniform in [0, 1): 53 bits of a SplitMix64 hash of (seed, stream, index).
inline double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return counter_uniform_keyed(counter_key(seed, stream), index);
}

/// A standard normal variate from two independent uniforms in [0, 1) (Box–Muller):
/// √(−2 ln(1 − u1)) cos(2π u2); 1 − u1 is in (0, 1], so the logarithm is finite.
inline double box_muller(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace vsclab
