// Filters: first-order lag, integrator, transfer function — frequency and time domain checks.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "../test_constants.h"
#include "vsclab/core/error.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/filters/transfer_function.h"
#include "vsclab/core/linearize.h"

namespace vsclab {
namespace {

using cd = std::complex<double>;
using vsclab_test::kPi;

/// Classical RK4 on block.derivatives() with constant input u, n steps of h from x.
std::vector<double> rk4(const ContinuousBlock& b, std::vector<double> x, double u, double h,
                        int n) {
  const std::size_t m = x.size();
  std::vector<double> k1(m), k2(m), k3(m), k4(m), tmp(m);
  const std::vector<double> uu{u};
  double t = 0.0;
  for (int s = 0; s < n; ++s, t += h) {
    b.derivatives(t, x, uu, k1);
    for (std::size_t i = 0; i < m; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    b.derivatives(t + 0.5 * h, tmp, uu, k2);
    for (std::size_t i = 0; i < m; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    b.derivatives(t + 0.5 * h, tmp, uu, k3);
    for (std::size_t i = 0; i < m; ++i) tmp[i] = x[i] + h * k3[i];
    b.derivatives(t + h, tmp, uu, k4);
    for (std::size_t i = 0; i < m; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return x;
}

double output_of(const ContinuousBlock& b, const std::vector<double>& x, double u) {
  std::vector<double> y(b.num_outputs());
  const std::vector<double> uu{u};
  b.output(0.0, x, uu, y);
  return y[0];
}

/// Polynomial in descending powers evaluated at s.
cd polyval(const std::vector<double>& c, cd s) {
  cd v = 0.0;
  for (double a : c) v = v * s + a;
  return v;
}

// ---------------------------------------------------------------------------------------------
// First-order lag

TEST(coreFirstOrderLag, DcGainAndMinus3dBPoint) {
  const FirstOrderLag lag;  // tau = 0.1 s, K = 1
  const StateSpace ss = linearize(lag);
  // The lag is linear, so central differences are exact up to rounding (~1e-16 relative).
  EXPECT_NEAR(std::abs(frequency_response(ss, 0.0)), 1.0, 1e-12);
  const cd g = frequency_response(ss, 1.0 / 0.1);
  EXPECT_NEAR(std::abs(g), 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(std::arg(g), -kPi / 4.0, 1e-12);
  EXPECT_NEAR(20.0 * std::log10(std::abs(g)), -3.0103, 1e-4);
}

TEST(coreFirstOrderLag, MagnitudeFollowsKOverSqrtOnePlusOmegaTauSquared) {
  const double tau = 0.37, K = 2.5;
  const FirstOrderLag lag({.tau_s = tau, .gain = K});
  const StateSpace ss = linearize(lag);
  EXPECT_NEAR(ss.A(0, 0), -1.0 / tau, 1e-9);
  EXPECT_NEAR(ss.B(0, 0), K / tau, 1e-9);
  EXPECT_EQ(ss.D(0, 0), 0.0);
  for (double w : {0.0, 0.1, 1.0 / tau, 10.0, 1e3}) {
    SCOPED_TRACE(w);
    const cd g = frequency_response(ss, w);
    EXPECT_NEAR(std::abs(g), K / std::sqrt(1.0 + w * w * tau * tau), 1e-9 * K);
    EXPECT_NEAR(std::arg(g), -std::atan(w * tau), 1e-9);
  }
  // -20 dB/decade well above the corner.
  const double a1 = std::abs(frequency_response(ss, 1e3 / tau)),
               a2 = std::abs(frequency_response(ss, 1e4 / tau));
  EXPECT_NEAR(20.0 * std::log10(a1 / a2), 20.0, 1e-4);
}

TEST(coreFirstOrderLag, StepResponseReachesOneMinusInvEAtTau) {
  const double tau = 0.1;
  const FirstOrderLag lag({.tau_s = tau});
  std::vector<double> x(1);
  lag.initial_state(x);
  ASSERT_EQ(x[0], 0.0);
  // RK4 with h = tau/1000: global error ~ (h/tau)^4 / 120 ≈ 1e-14, far below the tolerance.
  x = rk4(lag, x, 1.0, tau / 1000.0, 1000);
  EXPECT_NEAR(output_of(lag, x, 1.0), 1.0 - std::exp(-1.0), 1e-10);
  // ... and 1 - e^-5 at 5 tau (steady state approached, DC gain 1).
  x = rk4(lag, x, 1.0, tau / 1000.0, 4000);
  EXPECT_NEAR(output_of(lag, x, 1.0), 1.0 - std::exp(-5.0), 1e-10);
}

TEST(coreFirstOrderLag, InitialOutputAndNoFeedthrough) {
  const FirstOrderLag lag({.tau_s = 0.2, .gain = 1.0, .initial_output = 0.7});
  std::vector<double> x(1);
  lag.initial_state(x);
  EXPECT_EQ(x[0], 0.7);
  EXPECT_FALSE(lag.direct_feedthrough());
  EXPECT_EQ(output_of(lag, x, 123.0), 0.7);  // y = x, whatever u
  std::vector<double> dx(1);
  lag.derivatives(0.0, x, std::vector<double>{2.0}, dx);
  EXPECT_NEAR(dx[0], (2.0 - 0.7) / 0.2, 1e-15);
  EXPECT_EQ(lag.num_states(), 1);
  EXPECT_EQ(lag.type_name(), "first_order_lag");
}

// ---------------------------------------------------------------------------------------------
// Integrator

TEST(coreIntegrator, DerivativeIsGainTimesInput) {
  const Integrator in({.gain = 4.0, .initial_output = -1.5});
  std::vector<double> x(1), dx(1);
  in.initial_state(x);
  EXPECT_EQ(x[0], -1.5);
  for (double u : {-2.0, 0.0, 0.25, 7.0}) {
    in.derivatives(0.3, x, std::vector<double>{u}, dx);
    EXPECT_EQ(dx[0], 4.0 * u);
  }
  EXPECT_EQ(output_of(in, std::vector<double>{3.25}, 9.0), 3.25);
  EXPECT_FALSE(in.direct_feedthrough());
}

TEST(coreIntegrator, FrequencyResponseIsKOverJOmega) {
  const Integrator in({.gain = 4.0});
  const StateSpace ss = linearize(in);
  for (double w : {0.1, 1.0, 10.0}) {
    const cd g = frequency_response(ss, w);
    EXPECT_NEAR(std::abs(g), 4.0 / w, 1e-9 * 4.0 / w);
    EXPECT_NEAR(std::arg(g), -kPi / 2.0, 1e-12);
  }
  // Integrating a constant input for 1 s gives K u.
  const auto x = rk4(in, {0.0}, 0.5, 0.01, 100);
  EXPECT_NEAR(x[0], 2.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Transfer function

void expect_matches_polynomial_ratio(const TransferFunction& tf, const std::vector<double>& num,
                                     const std::vector<double>& den) {
  const StateSpace ss = linearize(tf);
  for (double w : {0.0, 0.1, 0.5, 1.0, 1.5, 3.0, 10.0, 100.0}) {
    SCOPED_TRACE(w);
    const cd s(0.0, w);
    const cd expected = polyval(num, s) / polyval(den, s);
    const cd got = frequency_response(ss, w);
    // Linear block: the realisation is exact up to the rounding of the finite differences.
    EXPECT_LT(std::abs(got - expected), 1e-8 * std::max(1.0, std::abs(expected)))
        << "got " << got << " expected " << expected;
  }
}

TEST(coreTransferFunction, BiproperSecondOrderMatchesGOfS) {
  const std::vector<double> num{2.0, 3.0, 5.0}, den{4.0, 1.5, 9.0};
  const TransferFunction tf({.numerator = num, .denominator = den});
  EXPECT_EQ(tf.num_states(), 2);
  EXPECT_TRUE(tf.direct_feedthrough());
  EXPECT_NEAR(linearize(tf).D(0, 0), 2.0 / 4.0, 1e-12);
  expect_matches_polynomial_ratio(tf, num, den);
}

TEST(coreTransferFunction, StrictlyProperMatchesGOfS) {
  const std::vector<double> num{3.0, 5.0}, den{4.0, 1.5, 9.0};
  const TransferFunction tf({.numerator = num, .denominator = den});
  EXPECT_FALSE(tf.direct_feedthrough());
  expect_matches_polynomial_ratio(tf, num, den);
  // A leading zero of a full-length numerator is the same strictly proper function.
  const TransferFunction padded({.numerator = {0.0, 3.0, 5.0}, .denominator = den});
  EXPECT_FALSE(padded.direct_feedthrough());
  expect_matches_polynomial_ratio(padded, num, den);
}

TEST(coreTransferFunction, ThirdOrderMatchesGOfS) {
  const std::vector<double> num{1.0, 0.0, 2.0}, den{2.0, 6.0, 6.0, 2.0};  // (s²+2) / 2(s+1)³
  const TransferFunction tf({.numerator = num, .denominator = den});
  EXPECT_EQ(tf.num_states(), 3);
  expect_matches_polynomial_ratio(tf, num, den);
}

TEST(coreTransferFunction, StaticGain) {
  const TransferFunction tf({.numerator = {3.0}, .denominator = {2.0}});
  EXPECT_EQ(tf.num_states(), 0);
  EXPECT_TRUE(tf.direct_feedthrough());
  EXPECT_EQ(output_of(tf, {}, 4.0), 6.0);
  EXPECT_EQ(tf.dc_gain(), 1.5);
}

TEST(coreTransferFunction, DefaultIsAUnitLag) {
  const TransferFunction tf;
  expect_matches_polynomial_ratio(tf, {1.0}, {1.0, 1.0});
  EXPECT_EQ(tf.dc_gain(), 1.0);
}

TEST(coreTransferFunction, DcGain) {
  const TransferFunction tf({.numerator = {2.0, 3.0, 5.0}, .denominator = {4.0, 1.5, 9.0}});
  EXPECT_DOUBLE_EQ(tf.dc_gain(), 5.0 / 9.0);
  EXPECT_NEAR(frequency_response(linearize(tf), 0.0).real(), 5.0 / 9.0, 1e-10);
  const TransferFunction integ({.numerator = {2.0}, .denominator = {1.0, 0.0}});
  EXPECT_TRUE(std::isinf(integ.dc_gain()));
}

TEST(coreTransferFunction, TimeDomainStepOfSecondOrder) {
  // G = 1/(s² + 2 s + 5): poles -1 ± 2j; unit step: y = 1/5 (1 − e^{−t}(cos 2t + ½ sin 2t)).
  const TransferFunction tf({.numerator = {1.0}, .denominator = {1.0, 2.0, 5.0}});
  const auto x = rk4(tf, {0.0, 0.0}, 1.0, 1e-3, 2000);
  const double t = 2.0;
  // RK4 at h = 1e-3 on |λ| ≈ 2.2: global error ~ 1e-13.
  EXPECT_NEAR(output_of(tf, x, 1.0),
              0.2 * (1.0 - std::exp(-t) * (std::cos(2 * t) + 0.5 * std::sin(2 * t))), 1e-11);
}

TEST(coreTransferFunction, ImproperNumeratorIsRefused) {
  try {
    TransferFunction tf({.numerator = {1.0, 2.0, 3.0}, .denominator = {1.0, 1.0}});
    FAIL() << "improper transfer function accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "numerator");
    EXPECT_NE(std::string(e.what()).find("transfer_function"), std::string::npos) << e.what();
  }
}

TEST(coreTransferFunction, ZeroLeadingDenominatorIsRefused) {
  try {
    TransferFunction tf({.numerator = {1.0}, .denominator = {0.0, 1.0, 1.0}});
    FAIL() << "a0 = 0 accepted";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), "denominator");
  }
}

TEST(coreTransferFunction, EmptyCoefficientListsAreRefused) {
  // The schema requires at least one coefficient in each list; a struct built in C++ must be
  // refused with a ParamError just like one loaded from a file.
  EXPECT_THROW(TransferFunction({.numerator = {1.0}, .denominator = {}}), ParamError);
  EXPECT_THROW(TransferFunction({.numerator = {}, .denominator = {1.0, 1.0}}), ParamError);
}

TEST(coreTransferFunction, BothListsEmptyAreRefused) {
  // Same rule with both lists empty. Run in a child process (death-test machinery) so that a
  // crash fails this test only instead of killing the whole executable: the child exits 0 only
  // if a ParamError was thrown.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        try {
          TransferFunction tf({.numerator = {}, .denominator = {}});
        } catch (const ParamError&) {
          std::exit(0);
        } catch (...) {
          std::exit(2);
        }
        std::exit(1);
      },
      ::testing::ExitedWithCode(0), "")
      << "exit 1: accepted; exit 2: another exception; killed by a signal: crashed";
}

TEST(coreTransferFunction, NonFiniteCoefficientsAreRefused) {
  EXPECT_THROW(TransferFunction({.numerator = {std::nan("")}, .denominator = {1.0, 1.0}}),
               ParamError);
  EXPECT_THROW(TransferFunction({.numerator = {1.0}, .denominator = {1.0, HUGE_VAL}}), ParamError);
}

}  // namespace
}  // namespace vsclab
