#include "vsclab/core/spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsclab {

void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit reversal
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  // Products written out: std::complex's operator* calls the Annex G inf/NaN helper (__muldc3).
  std::vector<double> wr(n / 2), wi(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) {
    const double ang = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    wr[k] = std::cos(ang), wi[k] = std::sin(ang);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2, stride = n / len;
    for (std::size_t i = 0; i < n; i += len)
      for (std::size_t k = 0; k < half; ++k) {
        const double cr = wr[k * stride], ci = wi[k * stride];
        const std::complex<double> v = a[i + k + half];
        const double vr = v.real() * cr - v.imag() * ci, vi = v.real() * ci + v.imag() * cr;
        const std::complex<double> u = a[i + k];
        a[i + k] = {u.real() + vr, u.imag() + vi};
        a[i + k + half] = {u.real() - vr, u.imag() - vi};
      }
  }
}

double dominant_frequency_hz(const std::vector<double>& x, double dt, double min_hz) {
  const std::size_t n = x.size();
  if (n < 8) return 0.0;
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  std::size_t m = 1;
  while (m < n) m <<= 1;
  std::vector<std::complex<double>> a(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double hann = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n - 1));
    a[i] = (x[i] - mean) * hann;
  }
  fft(a);
  const double df = 1.0 / (static_cast<double>(m) * dt);
  const auto k_min =
      static_cast<std::size_t>(std::ceil(std::max(2.0 / (static_cast<double>(n) * dt), min_hz) / df));
  std::size_t best = 0;
  double best_mag = 0.0;
  for (std::size_t k = std::max<std::size_t>(k_min, 1); k < m / 2; ++k)
    if (std::abs(a[k]) > best_mag) best_mag = std::abs(a[k]), best = k;
  if (best == 0 || best_mag <= 0.0) return 0.0;
  double shift = 0.0;
  if (best + 1 < m / 2 && best > k_min) {  // interpolate only between considered bins
    const double l = std::log(std::abs(a[best - 1]) + 1e-300), c = std::log(best_mag),
                 r = std::log(std::abs(a[best + 1]) + 1e-300);
    const double den = l - 2.0 * c + r;
    if (den < 0.0) shift = std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
  }
  return (static_cast<double>(best) + shift) * df;
}

}  // namespace vsclab
