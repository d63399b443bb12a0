// Actuators: ideal gain and the second-order actuator of eq. (6).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "../test_constants.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/error.h"
#include "vsclab/core/linearize.h"

namespace vsclab {
namespace {

using vsclab_test::kPi;

TEST(coreIdealGain, OutputIsGainTimesInput) {
  const IdealGain g({.gain = -2.5});
  EXPECT_EQ(g.num_states(), 0);
  EXPECT_TRUE(g.direct_feedthrough());
  std::vector<double> y(1);
  for (double u : {-3.0, 0.0, 0.1, 1e6}) {
    g.output(0.0, {}, std::vector<double>{u}, y);
    EXPECT_EQ(y[0], -2.5 * u);
  }
  const StateSpace ss = linearize(g);
  EXPECT_EQ(ss.A.size(), 0);
  EXPECT_NEAR(ss.D(0, 0), -2.5, 1e-12);
  EXPECT_NEAR(frequency_response(ss, 1e3).real(), -2.5, 1e-12);
  EXPECT_THROW(IdealGain({.gain = std::nan("")}), ParamError);
}

/// The paper's wire actuator, eq. (6): what the pantograph's studies state.
const SecondOrderActuatorParams kWireActuator{.omega_n_rad_s = 508.0354, .zeta = 0.1772};

TEST(coreSecondOrderActuator, DefaultsAreNeutral) {
  // A generic block: ω_n = 1 rad/s and the Butterworth damping, not the pantograph's actuator.
  const SecondOrderActuator a;
  EXPECT_EQ(a.params().omega_n_rad_s, 1.0);
  EXPECT_EQ(a.params().zeta, std::numbers::sqrt2 / 2.0);
  EXPECT_EQ(a.params().gain, 1.0);
  EXPECT_NEAR(std::abs(frequency_response(linearize(a), 1.0)), std::numbers::sqrt2 / 2.0, 1e-12);
  EXPECT_EQ(a.num_states(), 2);
  EXPECT_EQ(a.state_names(), (std::vector<std::string>{"f", "f_dot"}));
  EXPECT_FALSE(a.direct_feedthrough());
}

TEST(coreSecondOrderActuator, ResonancePeak) {
  const SecondOrderActuator a(kWireActuator);
  const double wn = a.params().omega_n_rad_s, z = a.params().zeta;
  const StateSpace ss = linearize(a);
  const double wr = wn * std::sqrt(1.0 - 2.0 * z * z);
  const double peak = 1.0 / (2.0 * z * std::sqrt(1.0 - z * z));
  // Fine grid over ±10 % of ω_r with spacing 1e-5 ω_r: |G| is flat at its maximum, so the grid
  // maximum is within ~1e-9 of the true peak and its location within 1e-5 relative.
  double best = 0.0, w_best = 0.0;
  for (int i = -10000; i <= 10000; ++i) {
    const double w = wr * (1.0 + 1e-5 * i);
    const double m = std::abs(frequency_response(ss, w));
    if (m > best) best = m, w_best = w;
  }
  EXPECT_NEAR(best / peak, 1.0, 1e-3);
  EXPECT_NEAR(w_best / wr, 1.0, 1e-3);
  // Independent literal values (computed by hand from ζ, ω_n): 2.8670 (+9.149 dB) at 491.82 rad/s.
  EXPECT_NEAR(best, 2.8670, 5e-4);
  EXPECT_NEAR(20 * std::log10(best), 9.149, 1e-3);
  EXPECT_NEAR(w_best, 491.82, 0.05);
}

TEST(coreSecondOrderActuator, DcGainAndNaturalFrequency) {
  const SecondOrderActuator a({.omega_n_rad_s = 50.0, .zeta = 0.3, .gain = 2.0});
  const StateSpace ss = linearize(a);
  EXPECT_NEAR(std::abs(frequency_response(ss, 0.0)), 2.0, 1e-9);
  // At ω_n: G = K / (2 j ζ) → |G| = K/(2ζ), phase −90°.
  const auto g = frequency_response(ss, 50.0);
  EXPECT_NEAR(std::abs(g), 2.0 / (2.0 * 0.3), 1e-8);
  EXPECT_NEAR(std::arg(g), -kPi / 2.0, 1e-9);
  // -40 dB/decade far above ω_n.
  const double r = std::abs(frequency_response(ss, 5e4)) / std::abs(frequency_response(ss, 5e5));
  EXPECT_NEAR(20 * std::log10(r), 40.0, 1e-3);
}

TEST(coreSecondOrderActuator, NoPeakAboveCriticalDamping) {
  // ζ ≥ 1/√2: |G| decreases monotonically from its DC value.
  const SecondOrderActuator a({.omega_n_rad_s = 100.0, .zeta = 0.75, .gain = 1.0});
  const StateSpace ss = linearize(a);
  double prev = std::abs(frequency_response(ss, 0.0));
  for (double w = 1.0; w < 1000.0; w *= 1.05) {
    const double m = std::abs(frequency_response(ss, w));
    EXPECT_LT(m, prev) << "w = " << w;
    prev = m;
  }
}

TEST(coreSecondOrderActuator, Derivatives) {
  const SecondOrderActuator a({.omega_n_rad_s = 10.0, .zeta = 0.5, .gain = 3.0});
  std::vector<double> dx(2);
  a.derivatives(0.0, std::vector<double>{0.2, -1.0}, std::vector<double>{0.5}, dx);
  EXPECT_EQ(dx[0], -1.0);
  EXPECT_NEAR(dx[1], 100.0 * (3.0 * 0.5 - 0.2) - 2.0 * 0.5 * 10.0 * (-1.0), 1e-12);
  EXPECT_THROW(SecondOrderActuator({.omega_n_rad_s = 0.0}), ParamError);
  EXPECT_THROW(SecondOrderActuator({.omega_n_rad_s = 1.0, .zeta = -0.1}), ParamError);
}

}  // namespace
}  // namespace vsclab
