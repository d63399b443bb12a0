// The spectrum helpers against the straightforward interleaved radix-2 implementation they
// replaced (kept here as the reference): the same values to the last bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <vector>

#include "vsclab/core/spectrum.h"

namespace vsclab {
namespace {

void reference_fft(std::vector<std::complex<double>>& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  if (n < 2) return;
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n / 2; ++k) {
    const double ang = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
    w[2 * k] = std::cos(ang), w[2 * k + 1] = std::sin(ang);
  }
  double* d = reinterpret_cast<double*>(a.data());
  for (std::size_t len = 2; len <= n; len <<= 1)
    for (std::size_t i = 0; i < n; i += len) {
      const std::size_t half = len / 2, stride = n / len;
      double* const b = d + 2 * i;
      double* const v = b + 2 * half;
      for (std::size_t k = 0; k < half; ++k) {
        const double cr = w[2 * k * stride], ci = w[2 * k * stride + 1];
        const double xr = v[2 * k], xi = v[2 * k + 1];
        const double vr = xr * cr - xi * ci, vi = xr * ci + xi * cr;
        const double ur = b[2 * k], ui = b[2 * k + 1];
        b[2 * k] = ur + vr, b[2 * k + 1] = ui + vi;
        v[2 * k] = ur - vr, v[2 * k + 1] = ui - vi;
      }
    }
}

double reference_dominant(const std::vector<double>& x, double dt, double min_hz) {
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
  reference_fft(a);
  const double df = 1.0 / (static_cast<double>(m) * dt);
  const auto k_min =
      static_cast<std::size_t>(std::ceil(std::max(2.0 / (static_cast<double>(n) * dt), min_hz) / df));
  std::size_t best = 0;
  double best_mag = 0.0;
  for (std::size_t k = std::max<std::size_t>(k_min, 1); k < m / 2; ++k)
    if (std::abs(a[k]) > best_mag) best_mag = std::abs(a[k]), best = k;
  if (best == 0 || best_mag <= 0.0) return 0.0;
  double shift = 0.0;
  if (best + 1 < m / 2 && best > k_min) {
    const double l = std::log(std::abs(a[best - 1]) + 1e-300), c = std::log(best_mag),
                 r = std::log(std::abs(a[best + 1]) + 1e-300);
    const double den = l - 2.0 * c + r;
    if (den < 0.0) shift = std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
  }
  return (static_cast<double>(best) + shift) * df;
}

std::vector<double> noisy_signal(std::size_t n, double f_hz, double dt, std::uint64_t seed) {
  std::vector<double> x(n);
  std::uint64_t s = seed;
  for (std::size_t i = 0; i < n; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
    x[i] = 0.3 * std::sin(2.0 * std::numbers::pi * f_hz * dt * static_cast<double>(i)) + std::sin(0.7 * dt * static_cast<double>(i)) + 0.05 * u;
  }
  return x;
}

TEST(coreSpectrum, FftIsBitIdenticalToTheReference) {
  for (std::size_t n : {1u, 2u, 4u, 8u, 16u, 1024u, 2048u, 4096u, 65536u}) {
    std::vector<std::complex<double>> a(n), b;
    std::uint64_t s = n;
    for (auto& v : a) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      v = {static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5, static_cast<double>((s >> 7) & 0xffff) / 65536.0 - 0.5};
    }
    b = a;
    fft(a);
    reference_fft(b);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_EQ(a[i].real(), b[i].real()) << "n = " << n << ", bin " << i;
      ASSERT_EQ(a[i].imag(), b[i].imag()) << "n = " << n << ", bin " << i;
    }
  }
}

TEST(coreSpectrum, DominantFrequencyIsBitIdenticalToTheReference) {
  struct Case {
    std::size_t n;
    double f_hz, dt, min_hz;
  };
  // Test 2's size (40 001 block means of h = 1e-4, a 65 536-point transform), odd sizes,
  // powers of two and their neighbours, and a minimum frequency above the peak.
  for (const Case& c : {Case{40001, 480.0, 2e-4, 5.0}, Case{40001, 480.0, 2e-4, 600.0}, Case{65536, 123.4, 1e-4, 5.0},
                        Case{65537, 250.0, 1e-4, 0.0}, Case{1000, 37.0, 1e-3, 5.0}, Case{8, 100.0, 1e-3, 0.0},
                        Case{9, 100.0, 1e-3, 0.0}, Case{4097, 1.0, 1e-2, 0.0}})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const auto x = noisy_signal(c.n, c.f_hz, c.dt, seed);
      EXPECT_EQ(dominant_frequency_hz(x, c.dt, c.min_hz), reference_dominant(x, c.dt, c.min_hz))
          << "n = " << c.n << ", seed " << seed;
    }
  // Two equal peaks (the first wins), a constant, zeros, tiny and huge amplitudes.
  std::vector<double> two(4096);
  for (std::size_t i = 0; i < two.size(); ++i) two[i] = std::cos(0.3 * static_cast<double>(i)) + std::cos(0.9 * static_cast<double>(i));
  for (double scale : {1.0, 1e-160, 1e-300, 1e150, 1e300}) {
    std::vector<double> x = two;
    for (double& v : x) v *= scale;
    EXPECT_EQ(dominant_frequency_hz(x, 1e-3, 0.0), reference_dominant(x, 1e-3, 0.0)) << "scale " << scale;
  }
  EXPECT_EQ(dominant_frequency_hz(std::vector<double>(100, 3.0), 1e-3), 0.0);
  EXPECT_EQ(dominant_frequency_hz(std::vector<double>(100, 0.0), 1e-3), 0.0);
}

}  // namespace
}  // namespace vsclab
