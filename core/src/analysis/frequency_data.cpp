#include "vsclab/core/analysis/frequency_data.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace vsclab::analysis {

FrequencyData frequency_data(const LinearPart& lp, const FrequencyBand& band) {
  FrequencyData d;
  d.omega_rad_s = log_grid(resolved(band, lp));
  double last = 0.0;
  for (std::size_t i = 0; i < d.omega_rad_s.size(); ++i) {
    const std::complex<double> w = lp.W(d.omega_rad_s[i]);
    double phase = std::arg(w);
    // Unwrap: the multiple of 2π that keeps the phase within π of the previous point.
    if (i > 0)
      phase += 2.0 * std::numbers::pi * std::round((last - phase) / (2 * std::numbers::pi));
    last = phase;
    d.magnitude.push_back(std::abs(w));
    d.magnitude_db.push_back(20.0 * std::log10(std::abs(w)));
    d.phase_deg.push_back(phase * 180.0 / std::numbers::pi);
    d.real.push_back(w.real());
    d.imag.push_back(w.imag());
  }
  return d;
}

}  // namespace vsclab::analysis
