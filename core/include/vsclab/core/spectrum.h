#pragma once
/// \file spectrum.h
/// Spectral helpers for metrics: the dominant frequency of a uniformly sampled signal. The
/// transform is Eigen's FFT (unsupported/Eigen/FFT, its default kissfft back end: Eigen is
/// already a dependency, and the back end is BSD-licensed), real input, half spectrum.

#include <vector>

namespace vsclab {

/// Frequency [Hz] of the largest peak of the amplitude spectrum of `x` sampled every `dt_s`:
/// mean removed, Hann window, zero-padded to a power of two, bins below 2/(N dt) skipped
/// (less than two periods in the record), peak refined by parabolic interpolation of the
/// log-magnitude. Only frequencies >= `min_hz` are considered. NaN ("no chattering") unless that
/// peak stands clearly above the spectrum: it is not on an edge of the considered band, and it is
/// 5 times (about 14 dB) the band's median magnitude, or the magnitude averaged over 17
/// neighbouring bins reaches 3 times (about 10 dB) the median somewhere (a broad chattering hump
/// counts, white noise does not); NaN also for a constant signal and fewer than 8 samples.
double dominant_frequency_hz(const std::vector<double>& x, double dt_s, double min_hz = 0.0);

}  // namespace vsclab
