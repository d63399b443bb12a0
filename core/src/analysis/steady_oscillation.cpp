#include "vsclab/core/analysis/steady_oscillation.h"

#include <algorithm>
#include <cassert>
#include <numbers>
#include <numeric>

namespace vsclab::analysis {

SteadyOscillation steady_oscillation(std::span<const double> t, std::span<const double> v) {
  assert(t.size() == v.size());
  SteadyOscillation m;
  if (v.size() < 3) return m;
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  m.amplitude = 0.5 * (*hi - *lo);
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double first = 0.0, last = 0.0;
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (!(v[k - 1] < m.mean && v[k] >= m.mean)) continue;
    const double tc = t[k - 1] + (t[k] - t[k - 1]) * (m.mean - v[k - 1]) / (v[k] - v[k - 1]);
    if (m.crossings == 0) first = tc;
    last = tc;
    ++m.crossings;
  }
  if (m.crossings >= 2) {
    m.omega_rad_s = 2.0 * std::numbers::pi * (m.crossings - 1) / (last - first);
    m.frequency_hz = m.omega_rad_s / (2.0 * std::numbers::pi);
  }
  return m;
}

}  // namespace vsclab::analysis
