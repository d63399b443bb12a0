// Exact Jacobians by automatic differentiation (dual.h, FusedBlock's jacobians(), linearize()):
// the dual numbers' rules, and each block's Jacobians against its closed form to 1e-12.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/dual.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/transfer_function.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/linearize.h"
#include "vsclab/plants/mass_spring_damper.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

/// Every entry within `rel` of the closed form, relative to the entry; a zero of the closed
/// form must come out exactly zero (no dependence is differentiated as exactly none).
void expect_closed_form(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double rel,
                        const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  for (Eigen::Index i = 0; i < want.rows(); ++i)
    for (Eigen::Index j = 0; j < want.cols(); ++j) {
      if (want(i, j) == 0.0)
        EXPECT_EQ(got(i, j), 0.0) << what << "(" << i << ", " << j << ")";
      else
        EXPECT_NEAR(got(i, j), want(i, j), rel * std::fabs(want(i, j)))
            << what << "(" << i << ", " << j << ")";
    }
}

void expect_state_space(const StateSpace& got, const StateSpace& want) {
  expect_closed_form(got.A, want.A, 1e-12, "A");
  expect_closed_form(got.B, want.B, 1e-12, "B");
  expect_closed_form(got.C, want.C, 1e-12, "C");
  expect_closed_form(got.D, want.D, 1e-12, "D");
}

Eigen::MatrixXd rows(int r, int c, std::vector<double> v) {
  Eigen::MatrixXd m(r, c);
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < c; ++j) m(i, j) = v[static_cast<std::size_t>(i * c + j)];
  return m;
}

TEST(Dual, RulesOfDifferentiation) {
  const Dual x(3.0, 1.0), c(2.0);  // d/dx at x = 3
  EXPECT_EQ((x * x).d, 6.0);
  EXPECT_EQ((c * x + c).d, 2.0);
  EXPECT_EQ((x - c * x).d, -1.0);
  EXPECT_DOUBLE_EQ((c / x).d, -2.0 / 9.0);
  EXPECT_DOUBLE_EQ((x / c).d, 0.5);
  EXPECT_DOUBLE_EQ(lane::Ops<Dual>::cos(x).d, -std::sin(3.0));
  EXPECT_DOUBLE_EQ(lane::Ops<Dual>::sin(x).d, std::cos(3.0));
  EXPECT_DOUBLE_EQ(lane::Ops<Dual>::sqrt(x).d, 0.5 / std::sqrt(3.0));
  // A branch chosen on the value differentiates the branch taken.
  EXPECT_EQ(lane::Ops<Dual>::select(x < c, c, x * x).d, 6.0);
  EXPECT_EQ(lane::Ops<Dual>::select(x > c, c, x * x).d, 0.0);
  // Masks combine as a batch's do (the pantograph's unilateral contact: both must hold).
  EXPECT_EQ(lane::Ops<Dual>::select((x > c) & (x < 4.0), c * x, x).d, 2.0);
  EXPECT_EQ(lane::Ops<Dual>::select((x > c) & (x > 4.0), c * x, x).d, 1.0);
  EXPECT_EQ(lane::Ops<Dual>::select((x > 4.0) | !(x > 4.0), c * x, x).d, 2.0);
  // The value is the double evaluation's, to the bit.
  const double xv = 3.0, cv = 2.0;
  EXPECT_EQ((x / c - x * x / (c + x)).v, xv / cv - xv * xv / (cv + xv));
}

TEST(Jacobians, MassSpringDamperIsItsClosedForm) {
  const double m = 2.0, c = 3.0, k = 50.0;
  const MassSpringDamper msd(
      {.mass_kg = m, .damping_N_s_per_m = c, .stiffness_N_per_m = k, .disturbance_N = 4.0});
  const StateSpace ss = linearize(msd, 0.3, {0.2, -1.0}, {7.0});
  // It measures its position and its velocity: y = (x, ẋ).
  expect_state_space(ss, {rows(2, 2, {0, 1, -k / m, -c / m}), rows(2, 1, {0, 1 / m}),
                          rows(2, 2, {1, 0, 0, 1}), rows(2, 1, {0, 0})});
}

TEST(Jacobians, FirstOrderLagIsItsClosedForm) {
  const double tau = 0.07, gain = 2.5;
  const FirstOrderLag lag({.tau_s = tau, .gain = gain});
  expect_state_space(
      linearize(lag, 0.0, {1.5}, {-2.0}),
      {rows(1, 1, {-1 / tau}), rows(1, 1, {gain / tau}), rows(1, 1, {1}), rows(1, 1, {0})});
}

TEST(Jacobians, SecondOrderActuatorIsItsClosedForm) {
  const double w = 300.0, zeta = 0.3, gain = 1.7;
  const SecondOrderActuator a({.omega_n_rad_s = w, .zeta = zeta, .gain = gain});
  expect_state_space(linearize(a, 0.0, {0.4, 3.0}, {5.0}),
                     {rows(2, 2, {0, 1, -w * w, -2 * zeta * w}), rows(2, 1, {0, w * w * gain}),
                      rows(1, 2, {1, 0}), rows(1, 1, {0})});
}

/// The frozen model (5) written out by hand from (2)–(4): what the plant's code once had.
StateSpace pantograph_closed_form(const Pantograph& p, double s) {
  const PantographParams& q = p.params();
  const CatenaryPoint c = p.catenary(s);
  const double k1 = q.k1_N_per_m, b1 = q.b1_N_s_per_m, m2 = q.m2_kg, k2 = q.k2_N_per_m,
               b2 = q.b2_N_s_per_m, m3 = q.m3_kg, k3 = q.k3_N_per_m, b3 = q.b3_N_s_per_m;
  const double mc = c.m_c, bc = c.b_c, kc = c.k_c;
  return {rows(6, 6,
               {0,
                1,
                0,
                0,
                0,
                0,  //
                -(kc + k1) / mc,
                -(bc + b1) / mc,
                k1 / mc,
                b1 / mc,
                0,
                0,  //
                0,
                0,
                0,
                1,
                0,
                0,  //
                k1 / m2,
                b1 / m2,
                -(k1 + k2) / m2,
                -(b1 + b2) / m2,
                k2 / m2,
                b2 / m2,  //
                0,
                0,
                0,
                0,
                0,
                1,  //
                0,
                0,
                k2 / m3,
                b2 / m3,
                -(k2 + k3) / m3,
                -(b2 + b3) / m3}),
          rows(6, 1, {0, 0, 0, 1 / m2, 0, 0}), rows(1, 6, {-k1, -b1, k1, b1, 0, 0}),
          rows(1, 1, {0})};
}

TEST(Jacobians, PantographFrozenAtMidSpanAndAtASupportIsItsClosedForm) {
  for (const double s : {30.0, 0.0}) {  // mid-span of the 60 m span, and a support
    SCOPED_TRACE(s);
    PantographParams pp;
    pp.v_max_m_s = 0.0;  // the train held at s0: the plant's Jacobian is the frozen model
    pp.s0_m = s;
    const Pantograph p(pp);
    const StateSpace want = pantograph_closed_form(p, s);
    // In contact (λ > 0 at this state): the unilateral contact is the bilateral one there.
    const StateSpace got = linearize(p, 0.0, {0.0, 0.0, 1e-3, 0.0, 0.0, 0.0}, {3.0});
    expect_state_space(got, want);
    const PantographFrozenModel f = p.frozen_model(s);
    expect_closed_form(f.A, want.A, 1e-12, "frozen A");
    expect_closed_form(f.B.col(0), want.B, 1e-12, "frozen B1");
    expect_closed_form(f.B.col(1), rows(6, 1, {0, 0, 0, 0, 0, 1 / pp.m3_kg}), 1e-12, "frozen B2");
    expect_closed_form(f.C, want.C, 1e-12, "frozen C");
  }
}

TEST(Jacobians, TheLostContactHasNoContactForce) {
  // Out of contact (λ raw < 0, unilateral): the contact force is zero, and so is its Jacobian.
  PantographParams pp;
  pp.v_max_m_s = 0.0;
  const Pantograph p(pp);
  const StateSpace ss = linearize(p, 0.0, {1e-2, 0.0, 0.0, 0.0, 0.0, 0.0}, {0.0});
  for (Eigen::Index j = 0; j < 6; ++j) EXPECT_EQ(ss.C(0, j), 0.0) << j;
  EXPECT_EQ(ss.A(3, 0), 0.0);  // the head no longer feels the wire
}

// G(s) = (2 s² + 3 s + 5) / (4 s³ + 8 s² + 12 s + 20): normalised a = (2, 3, 5), b = (0, 0.5,
// 0.75, 1.25); the controllable canonical form (transfer_function.h): A the companion matrix,
// B = e_n, C = (b_{n−i} − a_{n−i} b0) = (1.25, 0.75, 0.5), D = b0 = 0. A biproper one has
// D = b0 ≠ 0 and C less a b0.
TEST(Jacobians, TransferFunctionIsItsCanonicalForm) {
  const TransferFunction tf({.numerator = {2.0, 3.0, 5.0}, .denominator = {4.0, 8.0, 12.0, 20.0}});
  expect_state_space(linearize(tf, 0.0, {0.3, -0.2, 0.1}, {2.0}),
                     {rows(3, 3, {0, 1, 0, 0, 0, 1, -5, -3, -2}), rows(3, 1, {0, 0, 1}),
                      rows(1, 3, {1.25, 0.75, 0.5}), rows(1, 1, {0})});
  // (s + 3) / (2 s + 8): a1 = 4, b = (0.5, 1.5), C = 1.5 − 4 · 0.5, D = 0.5.
  const TransferFunction bi({.numerator = {1.0, 3.0}, .denominator = {2.0, 8.0}});
  expect_state_space(linearize(bi, 0.0, {0.7}, {-1.0}),
                     {rows(1, 1, {-4}), rows(1, 1, {1}), rows(1, 1, {-0.5}), rows(1, 1, {0.5})});
}

/// A block with calc() and no calc_t (a plug-in written the first way of fused_block.h):
/// 2/(s + 4) as ẋ = u − 4x, y = 2x.
class CalcOnlyLag final : public FusedBlock<CalcOnlyLag, Filter> {
 public:
  CalcOnlyLag() : Base("calc_only_lag", 1, 1, 1, false) {}
  void calc(double, ConstSpan x, ConstSpan u, Span y, Span dx) const {
    if (!y.empty()) y[0] = 2.0 * x[0];
    if (!dx.empty()) dx[0] = u[0] - 4.0 * x[0];
  }
};

TEST(Jacobians, ABlockWithoutTemplatesIsLinearisedByDifferences) {
  const CalcOnlyLag lag;
  std::vector<double> a(1), b(1), c(1), d(1);
  EXPECT_FALSE(lag.jacobians(0.0, std::vector<double>{0.0}, std::vector<double>{0.0},
                             {Span(a), Span(b), Span(c), Span(d)}));
  const StateSpace ss = linearize(lag);
  EXPECT_NEAR((ss.C * ss.B)(0, 0), 2.0, 1e-8);
  EXPECT_NEAR(ss.A(0, 0), -4.0, 1e-8);
}

TEST(Jacobians, CentralDifferencesAgreeAndAreNotExact) {
  // The same pantograph linearised both ways: agreement to 1e-6, and the differences are what
  // the exact path replaced (not bit-equal to the closed form).
  PantographParams pp;
  pp.v_max_m_s = 0.0;
  pp.s0_m = 17.0;
  const Pantograph p(pp);
  const std::vector<double> z{0.0, 0.0, 1e-3, 0.0, 0.0, 0.0};
  const StateSpace exact = linearize(p, 0.0, z, {3.0});
  const StateSpace diff = linearize(p, 0.0, z, {3.0}, 1e-6, Derivatives::CentralDifferences);
  EXPECT_LT((exact.A - diff.A).cwiseAbs().maxCoeff(), 1e-6 * exact.A.cwiseAbs().maxCoeff());
  EXPECT_NE((exact.A - diff.A).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace vsclab
