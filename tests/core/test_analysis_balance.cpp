// The harmonic balance (analysis/harmonic_balance.h) on linear parts given in closed form:
// the relay's solution where W crosses the negative real axis, Loeb's criterion on both sides,
// the filtering check, and what it refuses. Suites are named analysis* (`ctest -R analysis`).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../test_constants.h"
#include "sim_support.h"
#include "vsclab/core/analysis/harmonic_balance.h"
#include "vsclab/core/error.h"

namespace vsclab {
namespace {

using analysis::LinearPart;
using vsclab_test::kPi;

/// A linear part from σ's state space alone (the plant input is the command, σ the output),
/// with no hold's delay.
LinearPart linear_part_of(const StateSpace& sigma) {
  LinearPart lp;
  lp.to_sigma = sigma;
  lp.to_outputs = sigma;
  lp.to_plant_input = {Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                       Eigen::MatrixXd::Ones(1, 1)};
  lp.surface_row = Eigen::RowVectorXd::Ones(1);
  lp.sample_period_s = 1e-3;
  lp.delay_s = 0.0;
  return lp;
}

/// Controllable canonical form of n(s)/d(s), d monic of degree 3, n of degree ≤ 2:
/// n = n2 s² + n1 s + n0, d = s³ + d2 s² + d1 s + d0.
StateSpace third_order(double n2, double n1, double n0, double d2, double d1, double d0) {
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(3, 3);
  ss.A(0, 1) = 1.0;
  ss.A(1, 2) = 1.0;
  ss.A.row(2) << -d0, -d1, -d2;
  ss.B = Eigen::MatrixXd::Zero(3, 1);
  ss.B(2, 0) = 1.0;
  ss.C = Eigen::MatrixXd(1, 3);
  ss.C << n0, n1, n2;
  ss.D = Eigen::MatrixXd::Zero(1, 1);
  return ss;
}

TEST(analysisBalance, RelayOnThreeLagsIsStable) {
  // 1/(s + 1)³: −180° at ω = √3 where |W| = 1/8, so a = 4K/(8π); Im W rises through the axis.
  const LinearPart lp = linear_part_of(third_order(0, 0, 1, 3, 3, 1));
  const auto hb = analysis::harmonic_balance(lp, relay_describing_function(2.0));
  ASSERT_EQ(hb.size(), 1u);
  EXPECT_NEAR(hb[0].omega_rad_s, std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(hb[0].sigma_amplitude, 8.0 / (8.0 * kPi), 1e-9);
  EXPECT_NEAR(hb[0].command_amplitude, 4.0 * 2.0 / kPi, 1e-9);
  EXPECT_TRUE(hb[0].stable);
  EXPECT_GT(hb[0].loeb, 0.0);
  // |W(3jω)|/|W(jω)| = ((1 + 3)/(1 + 27))^{3/2}.
  EXPECT_NEAR(hb[0].filtering.ratio, std::pow(4.0 / 28.0, 1.5), 1e-9);
  EXPECT_TRUE(hb[0].filtering.passes);
}

TEST(analysisBalance, RelayWhereThePhaseRisesThroughMinus180IsUnstable) {
  // (s + 1)²/s³: the phase −270° + 2 atan ω rises through −180° at ω = 1, |W| = 2 there: the
  // orbit exists (a = 8K/π) but a larger amplitude grows (Loeb's criterion fails).
  const LinearPart lp = linear_part_of(third_order(1, 2, 1, 0, 0, 0));
  const auto hb = analysis::harmonic_balance(lp, relay_describing_function(1.0));
  ASSERT_EQ(hb.size(), 1u);
  EXPECT_NEAR(hb[0].omega_rad_s, 1.0, 1e-9);
  EXPECT_NEAR(hb[0].sigma_amplitude, 8.0 / kPi, 1e-9);
  EXPECT_FALSE(hb[0].stable);
  EXPECT_LT(hb[0].loeb, 0.0);
}

TEST(analysisBalance, ThePhaseLeadNeedsMoreLagThan180Degrees) {
  // 1/(s²(τ s + 1)) and N = (4V/(πa)) e^{jψ}: ωτ = tan ψ. Without the lead (the relay) the
  // phase −180° − atan ωτ never reaches −180°: no orbit in the band.
  const double tau = 0.1, psi = std::asin(0.8);
  const LinearPart lp = linear_part_of(third_order(0, 0, 1 / tau, 1 / tau, 0, 0));
  const auto hb = analysis::harmonic_balance(lp, phase_lead_relay_describing_function(1.0, psi));
  ASSERT_EQ(hb.size(), 1u);
  EXPECT_NEAR(hb[0].omega_rad_s * tau, std::tan(psi), 1e-9);
  EXPECT_TRUE(hb[0].stable);
  EXPECT_TRUE(analysis::harmonic_balance(lp, relay_describing_function(1.0)).empty());
}

TEST(analysisBalance, RefusesABadAmplitudeRangeOrBand) {
  const LinearPart lp = linear_part_of(third_order(0, 0, 1, 3, 3, 1));
  analysis::HarmonicBalanceOptions o;
  o.a_min = 1.0;
  o.a_max = 0.5;
  std::string m = config_error_message(
      [&] { analysis::harmonic_balance(lp, relay_describing_function(1.0), o); });
  EXPECT_TRUE(has(m, "a_min = 1 and a_max = 0.5 must satisfy 0 < a_min < a_max")) << m;
  o = {};
  o.band.omega_min_rad_s = 10.0;
  o.band.omega_max_rad_s = 1.0;
  m = config_error_message(
      [&] { analysis::harmonic_balance(lp, relay_describing_function(1.0), o); });
  EXPECT_TRUE(has(m, "omega_min_rad_s = 10 and omega_max_rad_s = 1 must satisfy")) << m;
}

}  // namespace
}  // namespace vsclab
