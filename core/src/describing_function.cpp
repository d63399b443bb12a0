#include "vsclab/core/describing_function.h"

#include <cmath>
#include <numbers>

namespace vsclab {

DescribingFunction relay_describing_function(double K, double offset) {
  return {
      "relay",
      [K](double a, double) { return std::complex<double>(4.0 * K / (std::numbers::pi * a), 0.0); },
      offset, K};
}

DescribingFunction saturation_describing_function(double K, double phi, double offset) {
  auto n = [K, phi](double a, double) {
    if (a <= phi) return std::complex<double>(K / phi, 0.0);
    const double r = phi / a;
    return std::complex<double>(
        2.0 * K / (std::numbers::pi * phi) * (std::asin(r) + r * std::sqrt(1.0 - r * r)), 0.0);
  };
  return {"saturation", n, offset, 0.0};
}

DescribingFunction phase_lead_relay_describing_function(double K, double psi, double offset) {
  const std::complex<double> lead = std::polar(1.0, psi);
  return {"relay with phase lead",
          [K, lead](double a, double) { return 4.0 * K / (std::numbers::pi * a) * lead; }, offset,
          0.0};
}

}  // namespace vsclab
