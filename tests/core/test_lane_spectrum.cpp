// The lanes' spectrum (core/src/lane_spectrum.h): W signals transformed at once on a batch must
// give each signal the bins of Eigen's FFT and the result of dominant_frequency_hz (spectrum.h),
// to the bit; a signal that is not finite, or too large, takes the scalar function.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "lane_test_support.h"
#include "spectrum_parts.h"
#include "vsclab/core/lanes.h"
#include "vsclab/core/spectrum.h"

namespace {

using vsclab::LaneArch;

#if VSCLAB_HAVE_LANES
using vsclab_test::same_bits;

/// Signal l of W, n samples at dt: a line of its own frequency, a harmonic, a drift of 0.5 over the
/// record and seeded noise; lane 1 is constant (no peak), lane 2 white noise only.
std::vector<double> lane_signal(std::size_t l, std::size_t n, double dt, std::mt19937_64& g) {
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(n);
  const double f = 37.0 + 11.3 * static_cast<double>(l), span = static_cast<double>(n) * dt;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    x[i] = std::sin(2.0 * std::numbers::pi * f * t) +
           0.3 * std::sin(2.0 * std::numbers::pi * 3.0 * f * t + 0.4) + 0.5 * t / span +
           0.2 * noise(g);
    if (l == 1) x[i] = 2.5;
    if (l == 2) x[i] = noise(g);
  }
  return x;
}

template <LaneArch Arch, std::size_t W>
void expect_bins_of_eigens_fft() {
  std::mt19937_64 g(20261224);
  std::normal_distribution<double> d(0.0, 1.0);
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  // Lengths whose complex half has radix-4 stages only (m = 8, 32, 2048, 32768) and one
  // radix-2 stage more (16, 64, 1024, 65536, 131072).
  for (const std::size_t m : {8u, 16u, 32u, 64u, 1024u, 2048u, 32768u, 65536u, 131072u}) {
    std::vector<double> w(m * W), re((m / 2 + 1) * W), im((m / 2 + 1) * W);
    for (double& v : w) v = d(g);
    vsclab::detail::lane_half_spectrum_of<Arch>(w.data(), m, re.data(), im.data());
    std::size_t differ = 0;
    for (std::size_t l = 0; l < W; ++l) {
      std::vector<double> x(m);
      for (std::size_t k = 0; k < m; ++k) x[k] = w[k * W + l];
      std::vector<std::complex<double>> bins;
      fft.fwd(bins, x);
      ASSERT_EQ(bins.size(), m / 2 + 1);
      for (std::size_t k = 0; k <= m / 2; ++k)
        if (!same_bits(bins[k].real(), re[k * W + l]) || !same_bits(bins[k].imag(), im[k * W + l]))
          if (++differ <= 3)
            ADD_FAILURE() << "m " << m << " lane " << l << " bin " << k << ": lanes "
                          << re[k * W + l] << " + " << im[k * W + l] << "i, Eigen " << bins[k];
    }
    EXPECT_EQ(differ, 0u) << "m " << m;
  }
}

/// std::abs of complex numbers on the batches: glibc's hypot written out (verified at first use
/// on this libm) on its common path, std::abs itself elsewhere; the bits of std::abs everywhere:
/// zeros, subnormals, each bound of the common path and around it, the two cases of its
/// correction (h ≤ 2 ay and above), huge and tiny parts, infinities and NaN.
template <LaneArch Arch, std::size_t W>
void expect_abs_of_complex() {
  std::vector<double> re, im;
  const double inf = std::numeric_limits<double>::infinity();
  const double special[] = {0.0,      -0.0,     5e-324,   1e-310,
                            0x1p-459, 0x1p-460, 0x1p+511, 0x1p+512,
                            1e308,    inf,      -inf,     std::numeric_limits<double>::quiet_NaN(),
                            1.0,      3.0};
  for (const double a : special)
    for (const double b : special) re.push_back(a), im.push_back(b);
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> e(-480.0, 530.0), r(-25.0, 0.0), u(0.5, 2.0);
  for (int i = 0; i < 400000; ++i) {
    const double x = std::pow(2.0, e(g));
    const double ratio = i % 3 == 0   ? std::pow(10.0, r(g))
                         : i % 3 == 1 ? u(g) / std::sqrt(3.0)
                                      : u(g);
    re.push_back(i % 2 ? x : -x), im.push_back(x * ratio);
  }
  while (re.size() % W) re.push_back(1.0), im.push_back(2.0);
  std::vector<double> out(re.size());
  const bool verified =
      vsclab::detail::lane_abs_of<Arch>(re.data(), im.data(), re.size(), out.data());
#if defined(__GLIBC__) && __GLIBC__ == 2 && __GLIBC_MINOR__ == 36
  EXPECT_TRUE(verified) << "glibc 2.36's hypot, which lane_spectrum.h writes out";
#endif
  std::size_t differ = 0;
  for (std::size_t i = 0; i < re.size(); ++i) {
    const double want = std::abs(std::complex<double>(re[i], im[i]));
    if (!(std::isnan(want) ? std::isnan(out[i]) : same_bits(want, out[i])) && ++differ <= 3)
      ADD_FAILURE() << std::hexfloat << "|" << re[i] << " + " << im[i] << " i|: lanes " << out[i]
                    << ", std::abs " << want;
  }
  EXPECT_EQ(differ, 0u) << "of " << re.size() << (verified ? "" : " (not verified: std::abs)");
}

template <LaneArch Arch, std::size_t W>
void expect_dominant_frequencies() {
  std::mt19937_64 g(7);
  const double dt = 1e-3;
  std::size_t lines = 0, cases = 0;
  for (const std::size_t n : {8u, 9u, 100u, 1000u, 4096u, 16385u, 40000u, 65536u}) {
    std::vector<std::vector<double>> s;
    for (std::size_t l = 0; l < W; ++l) s.push_back(lane_signal(l, n, dt, g));
    // The last lane takes the scalar function: one NaN, then an infinity, then values above
    // 1e250; in turn.
    const double odd[] = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(), 0.0};
    const std::size_t which = cases % 3;
    if (which < 2)
      s[W - 1][n / 2] = odd[which];
    else
      for (double& v : s[W - 1]) v *= 1e300;
    std::vector<double> x(n * W), f(W);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t l = 0; l < W; ++l) x[i * W + l] = s[l][i];
    for (const double min_hz : {0.0, 5.0}) {
      vsclab::detail::lane_dominant_frequencies_of<Arch>(x.data(), n, dt, min_hz, f.data());
      for (std::size_t l = 0; l < W; ++l) {
        const double want = vsclab::dominant_frequency_hz(s[l], dt, min_hz);
        EXPECT_TRUE(std::isnan(want) ? std::isnan(f[l]) : same_bits(want, f[l]))
            << "n " << n << " lane " << l << " min_hz " << min_hz << ": lanes " << f[l]
            << ", scalar " << want;
        // A line lane (0, or 3 … W − 2) has its peak found in a record of at least 1000 samples.
        if (n >= 1000 && (l == 0 || (l >= 3 && l + 1 < W))) {
          EXPECT_TRUE(std::isfinite(want)) << "n " << n << " lane " << l;
          ++lines;
        }
      }
    }
    ++cases;
  }
  EXPECT_EQ(lines, 2 * 5 * (W - 3));  // so the results compared are not all "no chattering"
}
#endif

VSCLAB_LANE_TESTS(LaneSpectrum, GivesEigensFftBins, expect_bins_of_eigens_fft)
VSCLAB_LANE_TESTS(LaneSpectrum, GivesTheMagnitudesOfStdAbs, expect_abs_of_complex)
VSCLAB_LANE_TESTS(LaneSpectrum, GivesTheScalarDominantFrequency, expect_dominant_frequencies)

}  // namespace
