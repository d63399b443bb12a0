#include "vsclab/core/analysis/frequency_band.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis {

FrequencyBand resolved(const FrequencyBand& band, const LinearPart& lp) {
  FrequencyBand b = band;
  if (b.omega_max_rad_s == 0.0) b.omega_max_rad_s = std::numbers::pi / lp.sample_period_s;
  if (b.omega_min_rad_s == 0.0) b.omega_min_rad_s = 1e-6 * b.omega_max_rad_s;
  if (!(b.omega_min_rad_s > 0.0 && b.omega_min_rad_s < b.omega_max_rad_s) ||
      !std::isfinite(b.omega_max_rad_s))
    throw ConfigError(
        fmt::format("frequency band: omega_min_rad_s = {} and omega_max_rad_s = {} "
                    "must satisfy 0 < omega_min_rad_s < omega_max_rad_s < inf",
                    b.omega_min_rad_s, b.omega_max_rad_s));
  if (b.points < 2)
    throw ConfigError(fmt::format("frequency band: points = {} must be >= 2", b.points));
  return b;
}

std::vector<double> log_grid(const FrequencyBand& b) {
  std::vector<double> w(static_cast<std::size_t>(b.points));
  const double l0 = std::log(b.omega_min_rad_s), l1 = std::log(b.omega_max_rad_s);
  for (int i = 0; i < b.points; ++i)
    w[static_cast<std::size_t>(i)] = std::exp(l0 + (l1 - l0) * i / (b.points - 1));
  w.back() = b.omega_max_rad_s;
  return w;
}

}  // namespace vsclab::analysis
