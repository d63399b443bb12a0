// Signal sources: step, ramp, sine, chirp and square, each against its closed form, their
// derivatives against finite differences, and the chirp's instantaneous frequency (the table,
// noise, sum, refused parameters and catalog entries: test_sources_table_noise.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sources_test_support.h"
#include "vsclab/core/sources/chirp_source.h"
#include "vsclab/core/sources/ramp_source.h"
#include "vsclab/core/sources/sine_source.h"
#include "vsclab/core/sources/square_source.h"
#include "vsclab/core/sources/step_source.h"

namespace vsclab {
namespace {

constexpr double kPi = std::numbers::pi;

// ---- step, ramp -------------------------------------------------------------------------

TEST(coreSources, StepJumpsAtItsTimeAndIsRightContinuous) {
  const StepSource s({.initial_value = -1.5, .final_value = 2.5, .t_step_s = 0.75});
  EXPECT_EQ(s.derivative_order(), 2);
  for (double t : {-10.0, 0.0, 0.7499999}) EXPECT_EQ(s.evaluate(t).value, -1.5) << t;
  for (double t : {0.75, 0.7500001, 3.0, 1e6}) EXPECT_EQ(s.evaluate(t).value, 2.5) << t;
  for (double t : {0.0, 0.75, 2.0}) {
    EXPECT_EQ(s.evaluate(t).d1, 0.0);
    EXPECT_EQ(s.evaluate(t).d2, 0.0);
  }
  // Away from the jump r is constant, so the differences are exactly 0 as claimed.
  expect_derivatives(s, {-1.0, 0.5, 1.0, 5.0}, 1e-3, 0.0, 0.0);
}

TEST(coreSources, RampIsHeldThenRisesWithItsSlope) {
  const RampSource s({.initial_value = 0.5, .slope_per_s = -2.0, .t_start_s = 1.0});
  EXPECT_EQ(s.derivative_order(), 2);
  EXPECT_EQ(s.evaluate(-3.0).value, 0.5);
  EXPECT_EQ(s.evaluate(0.999).d1, 0.0);
  EXPECT_EQ(s.evaluate(1.0).value, 0.5);
  EXPECT_EQ(s.evaluate(1.0).d1, -2.0);  // the right-hand slope at the kink
  EXPECT_DOUBLE_EQ(s.evaluate(3.25).value, 0.5 - 2.0 * 2.25);
  EXPECT_EQ(s.evaluate(3.25).d1, -2.0);
  EXPECT_EQ(s.evaluate(3.25).d2, 0.0);
  // Linear pieces: the differences are exact up to rounding (ε · |r| / h ≈ 1e-12).
  expect_derivatives(s, {-2.0, 0.5, 1.5, 4.0, 20.0}, 1e-3, 1e-9, 1e-9);
}

// ---- sine -------------------------------------------------------------------------------

TEST(coreSources, SineMatchesItsClosedFormAtKnownPoints) {
  const double a = 2.0, f = 0.5, phi = 0.3, off = 1.0, w = 2 * kPi * f;
  const SineSource s({.amplitude = a, .frequency_hz = f, .phase_rad = phi, .offset = off});
  EXPECT_EQ(s.derivative_order(), 2);
  EXPECT_DOUBLE_EQ(s.evaluate(0.0).value, off + a * std::sin(phi));
  // The peak, where ωt + φ = π/2: r = offset + A, ṙ = 0, r̈ = −A ω².
  const SourceValue peak = s.evaluate((kPi / 2 - phi) / w);
  EXPECT_NEAR(peak.value, off + a, 1e-14);
  EXPECT_NEAR(peak.d1, 0.0, 1e-14);
  EXPECT_NEAR(peak.d2, -a * w * w, 1e-13);
  // The rising zero crossing, ωt + φ = 2π: r = offset, ṙ = A ω (the largest slope), r̈ = 0.
  const SourceValue rise = s.evaluate((2 * kPi - phi) / w);
  EXPECT_NEAR(rise.value, off, 1e-14);
  EXPECT_NEAR(rise.d1, a * w, 1e-13);
  EXPECT_NEAR(rise.d2, 0.0, 1e-13);
  // Periodic with period 1/f.
  for (double t : {-0.3, 0.1, 7.7})
    EXPECT_NEAR(s.evaluate(t + 1 / f).value, s.evaluate(t).value, 1e-13);
}

TEST(coreSources, SineDerivativesMatchFiniteDifferences) {
  // A = 2, ω = 2π · 1.5: |r'''| ≤ A ω³ ≈ 1.7e3, h = 1e-5: truncation ≈ 2.8e-8, rounding ≈ 1e-10
  // for ṙ; for r̈ from ṙ, |r''''| ≤ A ω⁴ ≈ 1.6e4: ≈ 2.7e-7.
  const SineSource s({.amplitude = 2.0, .frequency_hz = 1.5, .phase_rad = -0.4, .offset = 3.0});
  expect_derivatives(s, grid(-1.0, 2.0, 37), 1e-5, 1e-7, 1e-6);
}

// ---- chirp ------------------------------------------------------------------------------

/// The zero crossings of r − offset on [from, to], each to about 1e-13 s by bisection.
std::vector<double> zero_crossings(const Source& s, double offset, double from, double to) {
  std::vector<double> out;
  const double dt = 1e-3;
  auto g = [&](double t) { return s.evaluate(t).value - offset; };
  for (double t = from; t + dt <= to; t += dt) {
    double lo = t, hi = t + dt;
    if ((g(lo) < 0) == (g(hi) < 0)) continue;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (lo + hi);
      ((g(m) < 0) == (g(lo) < 0) ? lo : hi) = m;
    }
    out.push_back(0.5 * (lo + hi));
  }
  return out;
}

/// Between two consecutive zero crossings the phase advances by π: ∫ f dt = 1/2. f is linear on
/// the sweep, so the integral is exactly f(midpoint) · spacing: f(mid) = 1 / (2 · spacing).
void expect_linear_sweep(const ChirpSource::Params& p) {
  const ChirpSource s(p);
  const auto zs = zero_crossings(s, p.offset, 0.0, p.t1_s + 2.0);
  ASSERT_GT(zs.size(), 10u);
  int in_sweep = 0, after = 0;
  for (std::size_t i = 0; i + 1 < zs.size(); ++i) {
    const double mid = 0.5 * (zs[i] + zs[i + 1]), measured = 0.5 / (zs[i + 1] - zs[i]);
    if (zs[i + 1] < p.t1_s) {
      EXPECT_NEAR(measured, p.f0_hz + (p.f1_hz - p.f0_hz) * mid / p.t1_s, 1e-8) << mid;
      ++in_sweep;
    } else if (zs[i] > p.t1_s) {
      EXPECT_NEAR(measured, p.f1_hz, 1e-8) << mid;  // held at f1 after t1
      ++after;
    }
  }
  EXPECT_GT(in_sweep, 5);
  EXPECT_GT(after, 2);
}

TEST(coreSources, ChirpInstantaneousFrequencySweepsLinearlyThenHolds) {
  expect_linear_sweep({.amplitude = 1.5,
                       .f0_hz = 0.5,
                       .f1_hz = 3.0,
                       .t1_s = 4.0,
                       .phase_rad = 0.2,
                       .offset = -0.5});
  expect_linear_sweep({.amplitude = 0.7,
                       .f0_hz = 4.0,
                       .f1_hz = 1.0,
                       .t1_s = 3.0,
                       .phase_rad = -1.0,
                       .offset = 2.0});  // a downward sweep
}

TEST(coreSources, ChirpMatchesItsClosedFormAndIsSmoothAcrossTheEndOfTheSweep) {
  // (f0 + f1) t1 / 2 = 6.56 cycles in the sweep: not a whole number, so a wrong phase at t1
  // cannot hide behind a multiple of 2π.
  const double a = 1.5, f0 = 0.5, f1 = 2.7, t1 = 4.1, phi = 0.2, off = -0.5;
  const ChirpSource s(
      {.amplitude = a, .f0_hz = f0, .f1_hz = f1, .t1_s = t1, .phase_rad = phi, .offset = off});
  EXPECT_EQ(s.derivative_order(), 2);
  EXPECT_DOUBLE_EQ(s.evaluate(0.0).value, off + a * std::sin(phi));
  EXPECT_DOUBLE_EQ(s.evaluate(0.0).d1, a * 2 * kPi * f0 * std::cos(phi));
  // Before t = 0 the frequency is f0, after t1 it is f1 from the phase reached at t1.
  EXPECT_NEAR(s.evaluate(-0.3).value, off + a * std::sin(phi - 2 * kPi * f0 * 0.3), 1e-14);
  const double theta1 = phi + kPi * (f0 + f1) * t1;
  for (double dt : {0.0, 0.05, 1.3}) {
    const SourceValue v = s.evaluate(t1 + dt);
    const double theta = theta1 + 2 * kPi * f1 * dt, w = 2 * kPi * f1;
    EXPECT_NEAR(v.value, off + a * std::sin(theta), 1e-12) << dt;
    EXPECT_NEAR(v.d1, a * w * std::cos(theta), 1e-11) << dt;
    EXPECT_NEAR(v.d2, -a * w * w * std::sin(theta), 1e-9) << dt;
  }
  // Continuous phase at t1: r and ṙ move by at most |ṙ|·2ε and |r̈|·2ε across it. Here
  // |ṙ| ≤ A 2π f1 ≈ 25 and |r̈| ≲ A (2π f1)² ≈ 430: with ε = 1e-10 that is 5e-9 and 9e-8; a
  // phase jump would move r by O(A).
  const double eps = 1e-10;
  const SourceValue before = s.evaluate(t1 - eps), after = s.evaluate(t1 + eps);
  EXPECT_NEAR(before.value, after.value, 1e-8);
  EXPECT_NEAR(before.d1, after.d1, 1e-6);
}

TEST(coreSources, ChirpDerivativesMatchFiniteDifferences) {
  // f ≤ 3 Hz, A = 1.5: |r'''| ≲ A (2π f)³ ≈ 1e4 plus sweep terms; h = 1e-5 gives ≈ 2e-7 for ṙ
  // and ≈ 2e-6 for r̈ (|r''''| ≲ 2e5). Points away from t = 0 and t1 = 4, where r̈ jumps.
  const ChirpSource s({.amplitude = 1.5,
                       .f0_hz = 0.5,
                       .f1_hz = 3.0,
                       .t1_s = 4.0,
                       .phase_rad = 0.2,
                       .offset = -0.5});
  std::vector<double> ts = grid(-1.0, -0.01, 7);
  for (double t : grid(0.01, 3.99, 31)) ts.push_back(t);
  for (double t : grid(4.01, 6.0, 9)) ts.push_back(t);
  expect_derivatives(s, ts, 1e-5, 1e-6, 1e-5);
}

// ---- square -----------------------------------------------------------------------------

TEST(coreSources, SquareIsHighForItsDutyOfEachPeriod) {
  const SquareSource s({.amplitude = 1.5, .frequency_hz = 2.0, .duty = 0.25, .offset = 0.5});
  EXPECT_EQ(s.derivative_order(), 2);
  EXPECT_EQ(s.evaluate(0.0).value, 2.0);    // position 0: high
  EXPECT_EQ(s.evaluate(0.1).value, 2.0);    // position 0.2 < 0.25
  EXPECT_EQ(s.evaluate(0.2).value, -1.0);   // position 0.4
  EXPECT_EQ(s.evaluate(0.49).value, -1.0);  // position 0.98
  EXPECT_EQ(s.evaluate(-0.4).value, 2.0);   // periods −0.8: position 0.2
  EXPECT_EQ(s.evaluate(0.3).d1, 0.0);
  EXPECT_EQ(s.evaluate(0.3).d2, 0.0);
  // Sampled evenly, off the edges, the fraction of high samples is the duty exactly.
  const int per_period = 1000, periods = 7;
  int high = 0;
  for (int i = 0; i < per_period * periods; ++i)
    high += s.evaluate((i + 0.5) / (per_period * 2.0)).value > 0.5;
  EXPECT_EQ(high, per_period * periods / 4);
}

TEST(coreSources, SquareWithHalfDutyIsTheSignOfTheSineAndPhaseShiftsIt) {
  const double f = 3.0, phi = 1.1, a = 0.8, off = -0.2;
  const SquareSource sq(
      {.amplitude = a, .frequency_hz = f, .duty = 0.5, .phase_rad = phi, .offset = off});
  const SquareSource shifted({.amplitude = a, .frequency_hz = f, .duty = 0.5, .offset = off});
  for (double t : grid(-1.0, 1.0, 401)) {
    const double s = std::sin(2 * kPi * f * t + phi);
    if (std::fabs(s) < 1e-6) continue;  // at an edge
    EXPECT_EQ(sq.evaluate(t).value, off + a * (s > 0 ? 1.0 : -1.0)) << t;
    // φ advances the wave by φ / (2π f).
    EXPECT_EQ(sq.evaluate(t).value, shifted.evaluate(t + phi / (2 * kPi * f)).value) << t;
  }
}

}  // namespace
}  // namespace vsclab
