#pragma once
// Helpers of the analysis tests: the loops they build and what they measure in a simulated
// steady window — the frequency from the zero crossings of σ about its mean, the amplitude as
// half the peak-to-peak.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "sim_support.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/surfaces/error_surface.h"

namespace vsclab {

/// The frequency and amplitude of a signal's steady oscillation.
struct Measured {
  double omega_rad_s = 0.0;
  double amplitude = 0.0;  ///< half the peak-to-peak
  int crossings = 0;       ///< upward crossings of the mean counted
};

/// Measures the column `name` of `out` for t ≥ t_from.
inline Measured measure(const MemorySink& out, const std::string& name, double t_from) {
  const auto t = out.column("t"), v = out.column(name);
  std::vector<double> tw, vw;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from) tw.push_back(t[k]), vw.push_back(v[k]);
  Measured m;
  if (vw.size() < 3) return m;
  const auto [lo, hi] = std::minmax_element(vw.begin(), vw.end());
  m.amplitude = 0.5 * (*hi - *lo);
  double mean = 0.0;
  for (const double x : vw) mean += x;
  mean /= static_cast<double>(vw.size());
  double first = 0.0, last = 0.0;
  for (std::size_t k = 1; k < vw.size(); ++k) {
    if (!(vw[k - 1] < mean && vw[k] >= mean)) continue;
    const double tc = tw[k - 1] + (tw[k] - tw[k - 1]) * (mean - vw[k - 1]) / (vw[k] - vw[k - 1]);
    if (m.crossings == 0) first = tc;
    last = tc;
    ++m.crossings;
  }
  if (m.crossings >= 2) m.omega_rad_s = 2.0 * std::numbers::pi * (m.crossings - 1) / (last - first);
  return m;
}

inline double rel(double predicted, double simulated) {
  return std::fabs(predicted - simulated) / std::fabs(simulated);
}

}  // namespace vsclab
