#pragma once
// Helpers of the analysis tests: the loops they build and what they measure in a simulated
// steady window — the frequency from the zero crossings of σ about its mean, the amplitude as
// half the peak-to-peak.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "sim_support.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/analysis/steady_oscillation.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/surfaces/error_surface.h"

namespace vsclab {

/// The frequency and amplitude of a signal's steady oscillation.
struct Measured {
  double omega_rad_s = 0.0;
  double amplitude = 0.0;  ///< half the peak-to-peak
  int crossings = 0;       ///< upward crossings of the mean counted
};

/// Measures the column `name` of `out` for t ≥ t_from (analysis/steady_oscillation.h).
inline Measured measure(const MemorySink& out, const std::string& name, double t_from) {
  const auto t = out.column("t"), v = out.column(name);
  std::vector<double> tw, vw;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from) tw.push_back(t[k]), vw.push_back(v[k]);
  const analysis::SteadyOscillation s = analysis::steady_oscillation(tw, vw);
  return {s.omega_rad_s, s.amplitude, s.crossings};
}

inline double rel(double predicted, double simulated) {
  return std::fabs(predicted - simulated) / std::fabs(simulated);
}

}  // namespace vsclab
