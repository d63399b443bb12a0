// The dominant frequency of a sampled signal (spectrum.h): against the known frequency of a
// sinusoid, against the same estimate computed with a direct DFT (no FFT), the minimum
// frequency, and the degenerate inputs.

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

/// The estimate of spectrum.h written out with a direct DFT of the windowed, zero-padded signal.
double dft_dominant(const std::vector<double>& x, double dt, double min_hz) {
  const std::size_t n = x.size();
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  std::size_t m = 1;
  while (m < n) m <<= 1;
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double hann = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                             static_cast<double>(n - 1));
    w[i] = (x[i] - mean) * hann;
  }
  auto mag = [&](std::size_t k) {
    std::complex<double> s = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      s += w[i] * std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(k * i % m) /
                                      static_cast<double>(m));
    return std::abs(s);
  };
  const double df = 1.0 / (static_cast<double>(m) * dt);
  const auto k_min = static_cast<std::size_t>(
      std::ceil(std::max(2.0 / (static_cast<double>(n) * dt), min_hz) / df));
  std::vector<double> a(m / 2 + 1, 0.0);
  for (std::size_t k = 0; k <= m / 2; ++k) a[k] = mag(k);
  const std::size_t k0 = std::max<std::size_t>(k_min, 1);
  std::size_t best = 0;
  for (std::size_t k = k0; k < m / 2; ++k)
    if (a[k] > a[best] || best == 0) best = k;
  // A clear oscillation: the peak is not on an edge of the band, and it is 5 times the band's
  // median, or a 17-bin average of the magnitude reaches 3 times it.
  if (best == k0 || best + 1 >= m / 2) return std::nan("");
  std::vector<double> band(a.begin() + static_cast<long>(k0), a.begin() + static_cast<long>(m / 2));
  const std::size_t width = std::min<std::size_t>(17, band.size());
  double best_avg = 0.0;
  for (std::size_t i = 0; i + width <= band.size(); ++i) {
    double sum = 0.0;
    for (std::size_t j = i; j < i + width; ++j) sum += band[j];
    best_avg = std::max(best_avg, sum / static_cast<double>(width));
  }
  std::sort(band.begin(), band.end());
  const double median = band[band.size() / 2];
  if (a[best] < 5.0 * median && best_avg < 3.0 * median) return std::nan("");
  double shift = 0.0;
  if (best + 1 < m / 2 && best > k_min) {
    const double l = std::log(std::max(a[best - 1] / a[best], 1e-300));
    const double r = std::log(std::max(a[best + 1] / a[best], 1e-300)), den = l + r;
    if (den < 0.0) shift = std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
  }
  return (static_cast<double>(best) + shift) * df;
}

/// 0.3 sin(2π f t) over a slow 0.7 rad/s wave and uniform noise of ±0.025.
std::vector<double> noisy_signal(std::size_t n, double f_hz, double dt, std::uint64_t seed) {
  std::vector<double> x(n);
  std::uint64_t s = seed;
  for (std::size_t i = 0; i < n; ++i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
    const double t = dt * static_cast<double>(i);
    x[i] = 0.3 * std::sin(2.0 * std::numbers::pi * f_hz * t) + std::sin(0.7 * t) + 0.05 * u;
  }
  return x;
}

TEST(coreSpectrum, FindsTheFrequencyOfASinusoidWithinATenthOfABin) {
  struct Case {
    std::size_t n;
    double f_hz, dt;
  };
  // Test 2's size (40 001 block means of h = 1e-4: a 65 536-point transform), a power of two,
  // a power of two plus one, small records; frequencies off the bins.
  for (const Case& c : {Case{40001, 480.3, 2e-4}, Case{65536, 123.4, 1e-4},
                        Case{65537, 250.7, 1e-4}, Case{1000, 37.2, 1e-3}, Case{4097, 11.1, 1e-2}}) {
    std::size_t m = 1;
    while (m < c.n) m <<= 1;
    const double df = 1.0 / (static_cast<double>(m) * c.dt);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const double f = dominant_frequency_hz(noisy_signal(c.n, c.f_hz, c.dt, seed), c.dt, 5.0);
      EXPECT_NEAR(f, c.f_hz, 0.1 * df) << "n = " << c.n << ", seed " << seed;
    }
  }
}

TEST(coreSpectrum, EqualsTheDirectDft) {
  for (std::size_t n : {8u, 9u, 300u, 1000u, 1024u, 1500u})
    for (double min_hz : {0.0, 5.0, 60.0}) {
      const auto x = noisy_signal(n, 37.2, 1e-3, n);
      const double fast = dominant_frequency_hz(x, 1e-3, min_hz),
                   direct = dft_dominant(x, 1e-3, min_hz);
      if (std::isnan(direct)) {
        EXPECT_TRUE(std::isnan(fast)) << "n = " << n << ", min_hz = " << min_hz << ": " << fast;
      } else {
        EXPECT_NEAR(fast, direct, 1e-9 * direct) << "n = " << n << ", min_hz = " << min_hz;
      }
    }
}

TEST(coreSpectrum, MinimumFrequencySkipsLowerPeaks) {
  // The slow wave (0.7 rad/s = 0.111 Hz, 22 periods in the record) is the largest peak; with
  // min_hz = 5 the 37.2 Hz one is reported.
  const auto x = noisy_signal(200000, 37.2, 1e-3, 7);
  EXPECT_NEAR(dominant_frequency_hz(x, 1e-3, 0.0), 0.7 / (2.0 * std::numbers::pi), 0.002);
  EXPECT_NEAR(dominant_frequency_hz(x, 1e-3, 5.0), 37.2, 0.01);
  // Above every peak only the noise is left: no peak stands clearly above it.
  EXPECT_TRUE(std::isnan(dominant_frequency_hz(x, 1e-3, 100.0)));
}

TEST(coreSpectrum, ScaleDoesNotMoveThePeakAndDegenerateInputsGiveZero) {
  const auto x = noisy_signal(4096, 61.0, 1e-3, 3);
  const double f = dominant_frequency_hz(x, 1e-3, 5.0);
  // (Not below ~1e-290: the transform then works on subnormal numbers, with fewer digits.)
  for (double scale : {1e-150, 1e-250, 1e150, 1e300}) {
    std::vector<double> y = x;
    for (double& v : y) v *= scale;
    EXPECT_NEAR(dominant_frequency_hz(y, 1e-3, 5.0), f, 1e-9 * f) << "scale " << scale;
  }
  EXPECT_TRUE(std::isnan(dominant_frequency_hz(std::vector<double>(100, 3.0), 1e-3)));
  EXPECT_TRUE(std::isnan(dominant_frequency_hz(std::vector<double>(100, 0.0), 1e-3)));
  EXPECT_TRUE(std::isnan(dominant_frequency_hz(std::vector<double>(7, 1.0), 1e-3)));
}

TEST(coreSpectrum, NoChatteringWithoutAClearPeak) {
  // A smooth transient (a decaying exponential, as a well-damped loop's error), white noise, and
  // the two together: no oscillation stands above the floor.
  const std::size_t n = 20000;
  const double dt = 1e-3;
  std::vector<double> transient(n), noise(n), both(n), hump(n, 0.0);
  std::uint64_t s = 5;
  auto uniform = [&] {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
  };
  for (std::size_t i = 0; i < n; ++i) {
    transient[i] = std::exp(-3.0 * dt * static_cast<double>(i));
    noise[i] = uniform();
    both[i] = transient[i] + 0.01 * noise[i];
  }
  for (const auto* x : {&transient, &noise, &both})
    EXPECT_TRUE(std::isnan(dominant_frequency_hz(*x, dt, 5.0)))
        << dominant_frequency_hz(*x, dt, 5.0);
  // A line 1/20 of the transient's size over the same noise is an oscillation.
  std::vector<double> line = both;
  for (std::size_t i = 0; i < n; ++i)
    line[i] += 0.05 * std::sin(2.0 * std::numbers::pi * 47.0 * dt * static_cast<double>(i));
  EXPECT_NEAR(dominant_frequency_hz(line, dt, 5.0), 47.0, 0.01);
  // So is a broad hump, as a sampled relay's chattering: 40 random-phase tones over 180–220 Hz,
  // none of them a dominant line, over the noise.
  for (int j = 0; j < 40; ++j) {
    const double f = 180.0 + 1.0 * j, ph = 2.0 * std::numbers::pi * (uniform() + 0.5);
    for (std::size_t i = 0; i < n; ++i)
      hump[i] += 0.01 * std::sin(2.0 * std::numbers::pi * f * dt * static_cast<double>(i) + ph);
  }
  for (std::size_t i = 0; i < n; ++i) hump[i] += 0.01 * noise[i];
  const double f_hump = dominant_frequency_hz(hump, dt, 5.0);
  EXPECT_GE(f_hump, 179.0);
  EXPECT_LE(f_hump, 220.0);
}

}  // namespace
}  // namespace vsclab
