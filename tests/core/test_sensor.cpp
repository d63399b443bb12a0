// Sensor: counter-based noise (deterministic, statistics), quantization, pass-through.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "vsclab/core/error.h"
#include "vsclab/core/sensor.h"

namespace vsclab {
namespace {

constexpr int kSamples = 100000;

double measure1(const Sensor& s, std::uint64_t j, double y) { return s.measure(0, j, y); }

struct Moments {
  double mean = 0, var = 0, min = 1e300, max = -1e300;
};

Moments noise_moments(const Sensor& s) {
  Moments m;
  double sum = 0, sum2 = 0;
  for (int j = 0; j < kSamples; ++j) {
    const double n = measure1(s, static_cast<std::uint64_t>(j), 0.0);
    sum += n, sum2 += n * n;
    m.min = std::min(m.min, n), m.max = std::max(m.max, n);
  }
  m.mean = sum / kSamples;
  m.var = sum2 / kSamples - m.mean * m.mean;
  return m;
}

TEST(coreSensor, NonePassesTheOutputThrough) {
  const Sensor s;
  for (double y : {-3.5, 0.0, 1e-300, 123.456}) EXPECT_EQ(measure1(s, 17, y), y);
  // Amplitude without a noise kind does nothing either.
  const Sensor s2({.noise = "none", .amplitude = {5.0}, .std_dev = {1.0}});
  EXPECT_EQ(measure1(s2, 3, 2.25), 2.25);
}

TEST(coreSensor, NoiseIsAPureFunctionOfSeedAndIndex) {
  const Sensor a({.noise = "uniform", .amplitude = {0.5}, .seed = 7});
  const Sensor b({.noise = "uniform", .amplitude = {0.5}, .seed = 7});
  const Sensor c({.noise = "uniform", .amplitude = {0.5}, .seed = 8});
  int same_as_other_seed = 0, same_as_next_index = 0;
  for (std::uint64_t j = 0; j < 1000; ++j) {
    const double v = measure1(a, j, 1.0);
    EXPECT_EQ(v, measure1(a, j, 1.0));  // same call twice
    EXPECT_EQ(v, measure1(b, j, 1.0));  // another object, same seed
    same_as_other_seed += v == measure1(c, j, 1.0);
    same_as_next_index += v == measure1(a, j + 1, 1.0);
  }
  EXPECT_EQ(same_as_other_seed, 0);
  EXPECT_EQ(same_as_next_index, 0);
}

TEST(coreSensor, ChannelsGetIndependentNoise) {
  const Sensor s({.noise = "gaussian", .std_dev = {1.0}, .seed = 3});
  std::vector<double> out(2);
  double sum01 = 0;
  for (std::uint64_t j = 0; j < 10000; ++j) {
    out[0] = s.measure(0, j, 0.0), out[1] = s.measure(1, j, 0.0);
    ASSERT_NE(out[0], out[1]);
    sum01 += out[0] * out[1];
  }
  // Correlation of independent unit normals over 1e4 samples: std 0.01; 5σ bound.
  EXPECT_LT(std::fabs(sum01 / 10000), 0.05);
}

TEST(coreSensor, CounterUniformIsInUnitInterval) {
  double lo = 1, hi = 0;
  for (std::uint64_t i = 0; i < 10000; ++i) {
    const double u = counter_uniform(42, 0, i);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u), hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1.0 - 1e-3);
  EXPECT_NE(counter_uniform(1, 2, 3), counter_uniform(1, 3, 3));
}

// The hash the noise is drawn from, written out here from SplitMix64's published constants: the
// keyed form (a stream's key hashed once, counter_key) gives the same bits as the three-level
// hash, and every channel's NoiseDraw gives Sensor::noise's values (uniform and Gaussian, with
// per-channel scales).
TEST(coreSensor, CounterDrawsAreTheSplitMix64HashOfSeedStreamAndIndex) {
  const auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  for (const std::uint64_t seed : {0ULL, 1ULL, 987654321ULL})
    for (const std::uint64_t stream : {0ULL, 1ULL, 6ULL})
      for (std::uint64_t j = 0; j < 50; j += 7) {
        const double want = static_cast<double>(mix(mix(mix(seed) ^ stream) ^ j) >> 11) * 0x1p-53;
        EXPECT_EQ(counter_uniform(seed, stream, j), want);
        EXPECT_EQ(counter_uniform_keyed(counter_key(seed, stream), j), want);
      }
  const Sensor u({.noise = "uniform", .amplitude = {0.5, 2.0}, .seed = 7});
  const Sensor g({.noise = "gaussian", .std_dev = {0.3, 1.5}, .seed = 8});
  for (const int c : {0, 1})
    for (std::uint64_t j = 0; j < 100; ++j) {
      const double uw = (c == 0 ? 0.5 : 2.0) * (2.0 * counter_uniform(7, 2 * c, j) - 1.0);
      const double gw = (c == 0 ? 0.3 : 1.5) *
                        box_muller(counter_uniform(8, 2 * c, j), counter_uniform(8, 2 * c + 1, j));
      EXPECT_EQ(u.noise(c, j), uw);
      EXPECT_EQ(u.noise_draw(c)(j), uw);
      EXPECT_EQ(g.noise(c, j), gw);
      EXPECT_EQ(g.noise_draw(c)(j), gw);
    }
  EXPECT_EQ(Sensor().noise_draw(0)(5), 0.0);
}

TEST(coreSensor, UniformNoiseStatistics) {
  const double a = 0.4;
  const Moments m = noise_moments(Sensor({.noise = "uniform", .amplitude = {a}, .seed = 11}));
  EXPECT_GE(m.min, -a);
  EXPECT_LE(m.max, a);
  // The extremes are approached (1e5 samples: gap to the bound ~ 2a/1e5).
  EXPECT_LT(m.min, -0.999 * a);
  EXPECT_GT(m.max, 0.999 * a);
  // std of the sample mean: a/√3/√N ≈ 1.8e-3 a → bound 1e-2 a (≈ 5.5σ).
  EXPECT_LT(std::fabs(m.mean), 1e-2 * a);
  // Relative std of the sample variance: √(4/45)·3/√N ≈ 2.8e-3 → bound 2 % (≈ 7σ).
  EXPECT_NEAR(m.var / (a * a / 3.0), 1.0, 0.02);
}

TEST(coreSensor, GaussianNoiseStatistics) {
  const double sd = 0.25;
  const Sensor s({.noise = "gaussian", .std_dev = {sd}, .seed = 5});
  const Moments m = noise_moments(s);
  // std of the mean: σ/√N ≈ 3.2e-3 σ → bound 2e-2 σ; relative std of the sample std: 1/√(2N)
  // ≈ 2.2e-3 → 2 %.
  EXPECT_LT(std::fabs(m.mean), 2e-2 * sd);
  EXPECT_NEAR(std::sqrt(m.var) / sd, 1.0, 0.02);
  // Shape: P(|n| < σ) = 0.6827 (std of the fraction ≈ 1.5e-3), and tails beyond 3σ exist but are
  // rare (expected 0.27 %, i.e. ~270 samples). A uniform of the same σ would give 0.577 and no
  // tail.
  int inside = 0, tail = 0;
  for (int j = 0; j < kSamples; ++j) {
    const double n = measure1(s, static_cast<std::uint64_t>(j), 0.0);
    inside += std::fabs(n) < sd;
    tail += std::fabs(n) > 3 * sd;
  }
  EXPECT_NEAR(static_cast<double>(inside) / kSamples, 0.6827, 0.01);
  EXPECT_GT(tail, 150);
  EXPECT_LT(tail, 400);
}

TEST(coreSensor, QuantizationRoundsToMultiples) {
  const Sensor s({.quantization_step = {0.25}});
  EXPECT_EQ(measure1(s, 0, 0.3), 0.25);
  EXPECT_EQ(measure1(s, 0, 0.38), 0.5);
  EXPECT_EQ(measure1(s, 0, -0.3), -0.25);
  EXPECT_EQ(measure1(s, 0, 1.0), 1.0);
  EXPECT_EQ(measure1(s, 0, 0.1), 0.0);
  // With noise, the result is still a multiple of the step, within half a step of y + n.
  const Sensor noisy(
      {.noise = "uniform", .amplitude = {1.0}, .quantization_step = {0.25}, .seed = 2});
  const Sensor raw({.noise = "uniform", .amplitude = {1.0}, .seed = 2});
  for (std::uint64_t j = 0; j < 1000; ++j) {
    const double q = measure1(noisy, j, 0.1);
    EXPECT_EQ(std::fmod(q, 0.25), 0.0) << q;
    EXPECT_LE(std::fabs(q - measure1(raw, j, 0.1)), 0.125);
  }
}

TEST(coreSensor, ParametersAreChecked) {
  try {
    Sensor s({.noise = "gausian"});
    FAIL() << "typo accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "noise");
    EXPECT_NE(std::string(e.what()).find("did you mean \"gaussian\""), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Sensor({.noise = "uniform", .amplitude = {-1.0}}), ParamError);
  EXPECT_THROW(Sensor({.std_dev = {-0.1}}), ParamError);
  EXPECT_THROW(Sensor({.sample_period_s = {-1e-3}}), ParamError);
  EXPECT_THROW(Sensor({.quantization_step = {std::nan("")}}), ParamError);
  EXPECT_THROW(Sensor({.seed = -1}), ParamError);
}

}  // namespace
}  // namespace vsclab
