#pragma once
/// \file frequency_data.h
/// W(jω) of a loop's linear part on a frequency grid, as plain columns: a Bode plot is
/// (omega, magnitude_db, phase_deg), a Nyquist plot (real, imag). The phase is unwrapped along
/// the grid (continuous, starting in (−180°, 180°]), so a lag past −180° reads as such.

#include <vector>

#include "vsclab/core/analysis/frequency_band.h"
#include "vsclab/core/analysis/linear_part.h"

namespace vsclab::analysis {

struct FrequencyData {
  std::vector<double> omega_rad_s;
  std::vector<double> magnitude;     ///< |W(jω)|
  std::vector<double> magnitude_db;  ///< 20 log10 |W(jω)|
  std::vector<double> phase_deg;     ///< arg W(jω), unwrapped [°]
  std::vector<double> real, imag;    ///< Re W(jω), Im W(jω)
};

/// W(jω) (with the hold's delay) on the band's log grid.
FrequencyData frequency_data(const LinearPart& lp, const FrequencyBand& band = {});

}  // namespace vsclab::analysis
