#pragma once
/// \file nearest_orbit.h
/// Of several predicted orbits (harmonic-balance solutions, sampled orbits), the one whose
/// frequency is nearest a simulated frequency, in ratio (|log(f / f_sim)|): which of coexisting
/// orbits a run reaches depends on its initial state, which the analysis does not decide
/// (docs/chattering.md, section 7), so tables and figures show the one the run is nearest.
/// Private to vsclab_studies (analysis_outputs.cpp, analysis_figures.cpp).

#include <cmath>
#include <cstddef>
#include <vector>

namespace vsclab {

/// The index in `orbits` of the one nearest `f_sim`, among those `keep` accepts; `orbits.size()`
/// when none is accepted. `frequency(o)` gives an orbit's frequency.
template <class T, class Frequency, class Keep>
std::size_t nearest_orbit(const std::vector<T>& orbits, double f_sim, Frequency frequency,
                          Keep keep) {
  std::size_t best = orbits.size();
  for (std::size_t i = 0; i < orbits.size(); ++i) {
    if (!keep(orbits[i])) continue;
    if (best == orbits.size() || std::fabs(std::log(frequency(orbits[i]) / f_sim)) <
                                     std::fabs(std::log(frequency(orbits[best]) / f_sim)))
      best = i;
  }
  return best;
}

/// The same over every orbit.
template <class T, class Frequency>
std::size_t nearest_orbit(const std::vector<T>& orbits, double f_sim, Frequency frequency) {
  return nearest_orbit(orbits, f_sim, frequency, [](const T&) { return true; });
}

}  // namespace vsclab
