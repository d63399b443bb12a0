#pragma once
/// \file frequency_band.h
/// The band of frequencies in which the analysis looks for chattering orbits, on a logarithmic
/// grid. Its default top is π/T, T the controller's sample period: a sampled law switches at
/// most once per sample, so no orbit is faster than two samples per period.

#include <vector>

namespace vsclab::analysis {

struct LinearPart;

struct FrequencyBand {
  double omega_min_rad_s = 0.0;  ///< 0: omega_max_rad_s · 1e-6
  double omega_max_rad_s = 0.0;  ///< 0: π / T (T: LinearPart::sample_period_s)
  int points = 2000;             ///< grid points, log-spaced, ends included
};

/// The band with its defaults resolved for `lp`; throws ConfigError unless
/// 0 < omega_min < omega_max and points ≥ 2.
FrequencyBand resolved(const FrequencyBand& band, const LinearPart& lp);

/// `points` log-spaced frequencies from omega_min to omega_max (a resolved band).
std::vector<double> log_grid(const FrequencyBand& band);

}  // namespace vsclab::analysis
