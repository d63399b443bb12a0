#include "vsclab/core/spectrum.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsclab {

namespace {

/// One stage: the butterflies of the block [a, a + len) (interleaved re, im) with the twiddles
/// w^(k n/len).
void stage(double* a, std::size_t len, std::size_t n, const double* w) {
  const std::size_t half = len / 2, stride = n / len;
  double* const v = a + 2 * half;
  for (std::size_t k = 0; k < half; ++k) {
    const double cr = w[2 * k * stride], ci = w[2 * k * stride + 1];
    const double xr = v[2 * k], xi = v[2 * k + 1];
    // Products written out: std::complex's operator* calls the Annex G inf/NaN helper (__muldc3).
    const double vr = xr * cr - xi * ci, vi = xr * ci + xi * cr;
    const double ur = a[2 * k], ui = a[2 * k + 1];
    a[2 * k] = ur + vr, a[2 * k + 1] = ui + vi;
    v[2 * k] = ur - vr, v[2 * k + 1] = ui - vi;
  }
}

/// The stages 2 … len of the block [a, a + len), depth first so that a block that fits in the
/// cache is finished before the next one is touched (breadth first, every stage streamed all
/// 16 n bytes through the cache). The butterflies and their twiddles are those of the usual
/// iterative loop, in another order across independent blocks: the result is the same.
void butterflies(double* a, std::size_t len, std::size_t n, const double* w) {
  constexpr std::size_t kInCache = 1024;  // 16 KiB of data
  if (len <= kInCache) {
    for (std::size_t l = 2; l <= len; l <<= 1)
      for (std::size_t i = 0; i < len; i += l) stage(a + 2 * i, l, n, w);
    return;
  }
  butterflies(a, len / 2, n, w);
  butterflies(a + len, len / 2, n, w);
  stage(a, len, n, w);
}

}  // namespace

void fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit reversal
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  if (n < 2) return;
  std::vector<double> w(n);  // w^k = exp(-2πik/n), k < n/2, as [re, im]
  for (std::size_t k = 0; k < n / 2; ++k) {
    const double ang = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    w[2 * k] = std::cos(ang), w[2 * k + 1] = std::sin(ang);
  }
  // std::complex<double> is an array of two doubles ([complex.numbers.general] p4).
  butterflies(reinterpret_cast<double*>(a.data()), n, n, w.data());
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
