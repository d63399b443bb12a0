#pragma once
/// \file spectrum_parts.h
/// (internal) The parts of dominant_frequency_hz (spectrum.h) that the lanes' spectrum
/// (lane_spectrum.h) shares with it: Eigen's own FFT plan for the half spectrum, the Hann window
/// and the peak search over the bins. Defined in spectrum.cpp, a unit of the baseline
/// instruction set, so that the per-architecture units call them and do not emit copies of
/// Eigen's inline code (tests/tools/check_lane_isa.sh).

#include <complex>
#include <cstddef>

#include "vsclab/core/lanes.h"

namespace vsclab::detail {

/// The plan of Eigen's kissfft (unsupported/Eigen/src/FFT/ei_kissfft_impl.h) for the half
/// spectrum of m real values, m a power of two ≥ 8: its complex transform of m/2 points (the
/// twiddles, and each stage's radix and the length that remains after it) and the m/4 twiddles
/// that recombine its output into the real input's bins. The numbers Eigen's FFT uses for that
/// size: spectrum.cpp takes them from a kissfft_impl<double>, which makes them as
/// dominant_frequency_hz's transform does.
struct HalfSpectrumPlan {
  std::size_t m = 0;                                    ///< the real transform's length
  const std::complex<double>* twiddles = nullptr;       ///< m/2 values
  const int* radix = nullptr;                           ///< each stage's radix
  const int* remainder = nullptr;                       ///< the length after each stage
  std::size_t stages = 0;                               ///< how many stages
  const std::complex<double>* real_twiddles = nullptr;  ///< m/4 values
};

/// This thread's plan for length m (made at the first call for m, then kept).
const HalfSpectrumPlan& half_spectrum_plan(std::size_t m);

/// The Hann window of n points, 0.5 − 0.5 cos(2πi/(n − 1)), as dominant_frequency_hz applies
/// it (this thread's, kept for the last n).
const double* hann_window(std::size_t n);

/// The length of the zero-padded transform of n samples: the least power of two ≥ n.
std::size_t padded_length(std::size_t n);

/// The magnitudes averaged over kSmoothBins neighbouring bins: the peak's "broad hump" test.
inline constexpr std::size_t kSmoothBins = 17;

/// Where the peak search of n samples at dt (min_hz) looks: the transform's length m, its bin
/// spacing df, the first bin of two periods in the record or min_hz (k_min), the band's first
/// bin k0 ≥ 1 and its size (bins k0 … m/2 − 1).
struct BandStart {
  std::size_t m;
  double df;
  std::size_t k_min, k0, size;
};
BandStart band_start(std::size_t n, double dt_s, double min_hz);

/// The result of dominant_frequency_hz for n samples (n ≥ 8) from the bins 0 … m/2 of its
/// windowed, zero-padded transform of length m = padded_length(n): the band's magnitudes
/// (std::abs of each bin), then peak_of_band. Uses this thread's workspace.
double peak_frequency_hz(const std::complex<double>* bins, std::size_t n, double dt_s,
                         double min_hz);

/// The largest of the band's magnitudes averaged over kSmoothBins neighbours (running sums, in
/// the band's order).
double smoothed_maximum(const double* band, std::size_t size);

/// The end of the peak search over the band `b` (band_start), from its magnitudes (b.size values,
/// reordered here), its first largest bin `best` (0: none) and magnitude, and its
/// smoothed_maximum: the clearness test (the band's median) and the interpolation of the peak.
double peak_of_band(const BandStart& b, double* band, std::size_t best, double best_mag,
                    double best_avg);

/// A buffer of this thread for `count` magnitudes, valid until the next call on this thread.
double* band_buffer(std::size_t count);

/// lane_dominant_frequencies (lane_spectrum.h) on the batches of Arch, for the tests: out[l] for
/// the W signals held side by side in x (n · W values, sample i of signal l at x[i · W + l]).
/// Defined in the per-architecture units (lanes_instances.inc); call it only where the CPU has
/// Arch.
template <LaneArch Arch>
void lane_dominant_frequencies_of(const double* x, std::size_t n, double dt_s, double min_hz,
                                  double* out);

/// LaneHalfSpectrum (lane_spectrum.h) on the batches of Arch, for the tests: the bins 0 … m/2
/// of the W real signals held side by side in w (m · W values, m a power of two ≥ 8) into re
/// and im ((m/2 + 1) · W values each, bin k of signal l at [k · W + l]).
template <LaneArch Arch>
void lane_half_spectrum_of(const double* w, std::size_t m, double* re, double* im);

/// std::abs of the complex numbers re[i] + i im[i] (n a multiple of W) on the batches of Arch
/// (lane_spectrum.h's lane_abs), for the tests; true when glibc's hypot written out was
/// verified here (otherwise each value took std::abs).
template <LaneArch Arch>
bool lane_abs_of(const double* re, const double* im, std::size_t n, double* out);

}  // namespace vsclab::detail
