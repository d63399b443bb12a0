// Linearisation, series connection and frequency response.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/linearize.h"
#include "vsclab/plants/mass_spring_damper.h"

namespace vsclab {
namespace {

using cd = std::complex<double>;

/// A nonlinear block: pendulum θ'' = −(g/l) sin θ − c θ' + u, output sin θ + u² (feedthrough).
class Pendulum final : public Plant {
 public:
  Pendulum() : Plant("test_pendulum", 2, 1, 1, true) {}

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = x[1];
    dx[1] = -9.81 * std::sin(x[0]) - 0.3 * x[1] + u[0];
  }
  void do_output(double, ConstSpan x, ConstSpan u, Span y) const override {
    y[0] = std::sin(x[0]) + u[0] * u[0];
  }
};

/// One input, two outputs [x, 2x] — to test size checks.
class TwoOut final : public Filter {
 public:
  TwoOut() : Filter("two_out", 1, 1, 2, false) {}

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = u[0] - x[0];
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override {
    y[0] = x[0], y[1] = 2 * x[0];
  }
};

TEST(coreLinearize, MassSpringDamperMatrices) {
  const MassSpringDamper msd({.mass_kg = 2.0, .damping_N_s_per_m = 3.0, .stiffness_N_per_m = 50.0});
  const StateSpace ss = linearize(msd);
  ASSERT_EQ(ss.A.rows(), 2);
  ASSERT_EQ(ss.B.cols(), 1);
  ASSERT_EQ(ss.C.rows(), 2);  // y = (x, ẋ)
  // Linear plant: central differences are exact up to rounding.
  EXPECT_NEAR(ss.A(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(ss.A(0, 1), 1.0, 1e-9);
  EXPECT_NEAR(ss.A(1, 0), -25.0, 1e-9);
  EXPECT_NEAR(ss.A(1, 1), -1.5, 1e-9);
  EXPECT_NEAR(ss.B(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(ss.B(1, 0), 0.5, 1e-9);
  EXPECT_NEAR(ss.C(0, 0), 1.0, 1e-9);
  EXPECT_NEAR(ss.C(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(ss.C(1, 0), 0.0, 1e-9);
  EXPECT_NEAR(ss.C(1, 1), 1.0, 1e-9);
  EXPECT_NEAR(ss.D(0, 0), 0.0, 1e-9);
  EXPECT_NEAR(ss.D(1, 0), 0.0, 1e-9);
  // G(jω) = 1 / (k − m ω² + j c ω) to the position, jω G(jω) to the velocity.
  for (double w : {0.0, 1.0, 5.0, 10.0, 100.0}) {
    const cd expected = 1.0 / cd(50.0 - 2.0 * w * w, 3.0 * w);
    EXPECT_LT(std::abs(frequency_response(ss, w) - expected), 1e-9 * std::abs(expected)) << w;
    EXPECT_LT(std::abs(frequency_response(ss, w, 1) - cd(0.0, w) * expected),
              1e-9 * std::abs(expected) * std::max(1.0, w))
        << w;
  }
}

TEST(coreLinearize, NonlinearBlockAroundAnOperatingPoint) {
  const Pendulum p;
  const double th = std::numbers::pi / 6, u = 0.4;
  const StateSpace ss = linearize(p, 0.0, {th, 0.2}, {u});
  // Central differences with δ = 1e-6: truncation δ²/6 · |f'''| ~ 1e-12, rounding ~ ε/δ ~ 1e-10.
  EXPECT_NEAR(ss.A(1, 0), -9.81 * std::cos(th), 1e-8);
  EXPECT_NEAR(ss.A(1, 1), -0.3, 1e-8);
  EXPECT_NEAR(ss.B(1, 0), 1.0, 1e-8);
  EXPECT_NEAR(ss.C(0, 0), std::cos(th), 1e-8);
  EXPECT_NEAR(ss.D(0, 0), 2 * u, 1e-8);
  // Around the bottom (θ = 0) the small-angle pendulum: A(1,0) = −g/l.
  EXPECT_NEAR(linearize(p).A(1, 0), -9.81, 1e-8);
}

TEST(coreLinearize, WrongSizeOperatingPointIsRefused) {
  const Pendulum p;
  EXPECT_THROW(linearize(p, 0.0, {0.0}), ConfigError);
  EXPECT_THROW(linearize(p, 0.0, {0.0, 0.0}, {0.0, 0.0}), ConfigError);
}

TEST(coreSeries, TwoLagsMultiply) {
  const FirstOrderLag a({.tau_s = 0.1, .gain = 2.0}), b({.tau_s = 0.5});
  const StateSpace s = series(linearize(a), linearize(b));
  ASSERT_EQ(s.A.rows(), 2);
  for (double w : {0.0, 1.0, 2.0, 10.0, 50.0}) {
    const cd expected = 2.0 / cd(1.0, 0.1 * w) / cd(1.0, 0.5 * w);
    EXPECT_LT(std::abs(frequency_response(s, w) - expected), 1e-9 * std::abs(expected)) << w;
  }
}

TEST(coreSeries, FeedthroughBlocksOnEitherSide) {
  const FirstOrderLag lag({.tau_s = 0.2});
  const IdealGain k({.gain = -3.0});
  const StateSpace before = series(linearize(k), linearize(lag));
  const StateSpace after = series(linearize(lag), linearize(k));
  for (double w : {0.0, 5.0, 20.0}) {
    const cd expected = -3.0 / cd(1.0, 0.2 * w);
    EXPECT_LT(std::abs(frequency_response(before, w) - expected), 1e-9) << w;
    EXPECT_LT(std::abs(frequency_response(after, w) - expected), 1e-9) << w;
  }
  const StateSpace kk = series(linearize(k), linearize(k));
  EXPECT_NEAR(kk.D(0, 0), 9.0, 1e-9);
}

TEST(coreSeries, SizeMismatchIsRefused) {
  const TwoOut two;
  const FirstOrderLag lag;
  EXPECT_THROW(series(linearize(two), linearize(lag)), ConfigError);
  // Picking one output of a MIMO response works.
  const StateSpace ss = linearize(two);
  EXPECT_LT(std::abs(frequency_response(ss, 1.0, 1, 0) - 2.0 / cd(1.0, 1.0)), 1e-9);
}

}  // namespace
}  // namespace vsclab
