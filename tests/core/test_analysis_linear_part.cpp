// The linear part W(s) of a loop (analysis/linear_part.h) against closed forms, and what it
// refuses. Suites are named analysis* (`ctest -R analysis`).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numbers>

#include "../test_constants.h"
#include "analysis_support.h"
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/analysis/frequency_data.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/predictions.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/surfaces/linear_surface.h"
#include "vsclab/plants/double_integrator.h"
#include "vsclab/plants/mass_spring_damper.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

using analysis::linear_part;
using analysis::LinearPart;
using cd = std::complex<double>;
using vsclab_test::kPi;

std::shared_ptr<const Controller> relay(double K = 1.0, double u0 = 0.0) {
  return std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = K, .phi = 0.0, .u0 = u0});
}

ClosedLoop loop_of(std::shared_ptr<const Plant> plant, std::shared_ptr<const Actuator> act,
                   std::vector<std::shared_ptr<const Filter>> filters,
                   std::shared_ptr<const Controller> law = relay()) {
  ClosedLoop loop;
  loop.plant = std::move(plant);
  loop.actuator = std::move(act);
  loop.filters = std::move(filters);
  loop.controller = std::move(law);
  return loop;
}

/// W(jω) without the hold's delay.
cd undelayed(const LinearPart& lp, double w) { return lp.W(w) * std::polar(1.0, w * lp.delay_s); }

TEST(analysisLinearPart, IntegratorAndLagInSeriesWithAMassSpringDamper) {
  // W(s) = (K_i/s) · K_l/(τ s + 1) · 1/(m s² + c s + k), σ = y − r.
  const double Ki = 2.0, Kl = 3.0, tau = 0.05, m = 2.0, c = 1.5, k = 80.0;
  const ClosedLoop loop =
      loop_of(std::make_shared<MassSpringDamper>(MassSpringDamperParams{
                  .mass_kg = m, .damping_N_s_per_m = c, .stiffness_N_per_m = k}),
              std::make_shared<IdealGain>(),
              {std::make_shared<Integrator>(IntegratorParams{.gain = Ki}),
               std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = tau, .gain = Kl})});
  const LinearPart lp = linear_part(loop, settings(1.0, 1e-4));
  EXPECT_EQ(lp.to_sigma.A.rows(), 4);
  EXPECT_EQ(lp.relative_degree, 4);
  for (const double w : {0.1, 1.0, 6.3, 50.0, 900.0}) {
    const cd s(0.0, w);
    const cd expected = Ki / s * Kl / (tau * s + 1.0) / (m * s * s + c * s + k);
    EXPECT_LT(std::abs(undelayed(lp, w) - expected), 1e-7 * std::abs(expected)) << w;
  }
}

TEST(analysisLinearPart, SecondOrderActuatorAndALinearSurface) {
  // Double integrator behind the wire actuator, σ = 1.5 x1 + x2: W = G_a(s) (s + 1.5)/s².
  const double wn = 508.0354, zeta = 0.1772;
  ClosedLoop loop = loop_of(std::make_shared<DoubleIntegrator>(),
                            std::make_shared<SecondOrderActuator>(SecondOrderActuatorParams{
                                .omega_n_rad_s = wn, .zeta = zeta, .gain = 1.0}),
                            {});
  loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {1.5, 1.0}});
  const LinearPart lp = linear_part(loop, settings(1.0, 1e-4));
  EXPECT_NEAR(lp.surface_row(0), 1.5, 1e-9);
  EXPECT_NEAR(lp.surface_row(1), 1.0, 1e-9);
  EXPECT_EQ(lp.relative_degree, 3);  // actuator 2, plant to x2 1, minus the surface's zero
  EXPECT_NEAR(analysis::high_frequency_gain(lp.to_sigma, 3), wn * wn, 1e-6 * wn * wn);
  for (const double w : {1.0, 491.8, 508.0354, 3000.0}) {
    const cd s(0.0, w);
    const cd expected = wn * wn / (s * s + 2.0 * zeta * wn * s + wn * wn) * (s + 1.5) / (s * s);
    EXPECT_LT(std::abs(undelayed(lp, w) - expected), 1e-7 * std::abs(expected)) << w;
  }
  // The actuator's resonance peak K/(2ζ√(1 − ζ²)) on the plant input.
  const double wr = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
  EXPECT_NEAR(std::abs(lp.plant_input(wr)), 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta)),
              1e-6);
}

TEST(analysisLinearPart, TheHoldIsADelayOfHalfThePeriod) {
  ClosedLoop loop =
      loop_of(std::make_shared<MassSpringDamper>(), std::make_shared<IdealGain>(), {});
  loop.controller_slot.sample_period_s = 2e-3;
  const LinearPart lp = linear_part(loop, settings(1.0, 1e-4));
  EXPECT_DOUBLE_EQ(lp.sample_period_s, 2e-3);
  EXPECT_DOUBLE_EQ(lp.delay_s, 1e-3);
  for (const double w : {1.0, 10.0, 300.0}) {
    const cd g = 1.0 / (cd(0.0, w) * cd(0.0, w) + 2.0 * cd(0.0, w) + 100.0);
    const cd expected = g * std::exp(cd(0.0, -w * 1e-3));
    EXPECT_LT(std::abs(lp.W(w) - expected), 1e-9 * std::abs(g));
  }
  // Sampled every step, the period is the step.
  loop.controller_slot.sample_period_s = 0.0;
  EXPECT_DOUBLE_EQ(linear_part(loop, settings(1.0, 1e-4)).delay_s, 5e-5);
}

TEST(analysisLinearPart, FrozenPantographInContact) {
  // v_max = 0: frozen at s0, at its static equilibrium. λ from the wire force: relative degree
  // one with C B1 = b1/m2 (657.9 s⁻¹), then C A B1 of Section I.
  PantographParams pp;
  pp.v_max_m_s = 0.0;
  pp.s0_m = 30.0;
  const auto plant = std::make_shared<Pantograph>(pp);
  ClosedLoop loop = loop_of(plant, std::make_shared<IdealGain>(), {}, relay(200.0, -40.0));
  loop.saturation = Saturation({.upper = 0.0});
  const LinearPart lp = linear_part(loop, settings(1.0, 1e-4));
  EXPECT_EQ(lp.point.command, -40.0);  // the law's offset u0
  EXPECT_EQ(lp.point.plant.u[0], -40.0);
  // σ = λ − r with r = 0: the orbit's centre holds λ = 0, the wire force −F = −140 N.
  ASSERT_EQ(lp.centre_plant_input.size(), 1u);
  EXPECT_NEAR(lp.centre_plant_input[0], -140.0, 1e-6);
  EXPECT_NEAR(lp.saturation_margin, 140.0, 1e-6);
  RunSettings at_100 = settings(1.0, 1e-4);
  at_100.reference = 100.0;  // λ = 100 N: the wire force −40 N, 40 N from f_c ≤ 0
  EXPECT_NEAR(linear_part(loop, at_100).centre_plant_input[0], -40.0, 1e-6);
  EXPECT_NEAR(linear_part(loop, at_100).saturation_margin, 40.0, 1e-6);
  EXPECT_EQ(lp.relative_degree, 1);
  EXPECT_NEAR(analysis::high_frequency_gain(lp.to_sigma, 1), plant->cb1(), 1e-6 * plant->cb1());
  EXPECT_NEAR(analysis::high_frequency_gain(lp.to_sigma, 2), plant->cab1(30.0),
              1e-5 * std::fabs(plant->cab1(30.0)));
  EXPECT_NEAR(plant->cb1(), 5000.0 / 7.6, 1e-9);
  // The frozen model (5) at s0 itself.
  const PantographFrozenModel f = plant->frozen_model(30.0);
  for (const double w : {1.0, 30.0, 1000.0}) {
    const Eigen::MatrixXcd M = cd(0.0, w) * Eigen::MatrixXcd::Identity(6, 6) - f.A.cast<cd>();
    const cd expected = (f.C.cast<cd>() * M.partialPivLu().solve(f.B.col(0).cast<cd>()))(0);
    EXPECT_LT(std::abs(undelayed(lp, w) - expected), 1e-6 * std::abs(expected)) << w;
  }
  // With the integrator of Test 1: relative degree two, the same gain.
  loop.filters = {std::make_shared<Integrator>()};
  loop.controller =
      std::make_shared<Suboptimal2Vsc>(Suboptimal2VscParams{.V = 3000.0, .beta = 0.9});
  const LinearPart lp1 = linear_part(loop, settings(1.0, 1e-4));
  EXPECT_EQ(lp1.point.command, 0.0);
  EXPECT_EQ(lp1.relative_degree, 2);
  EXPECT_NEAR(analysis::high_frequency_gain(lp1.to_sigma, 2), plant->cb1(), 1e-6 * plant->cb1());
}

TEST(analysisLinearPart, BodeAndNyquistData) {
  const ClosedLoop loop = loop_of(std::make_shared<MassSpringDamper>(),
                                  std::make_shared<IdealGain>(), {std::make_shared<Integrator>()});
  const LinearPart lp = linear_part(loop, settings(1.0, 1e-4));
  const analysis::FrequencyData d =
      analysis::frequency_data(lp, {.omega_min_rad_s = 0.1, .omega_max_rad_s = 1e3, .points = 401});
  ASSERT_EQ(d.omega_rad_s.size(), 401u);
  EXPECT_DOUBLE_EQ(d.omega_rad_s.front(), 0.1);
  EXPECT_DOUBLE_EQ(d.omega_rad_s.back(), 1e3);
  // 1/(s (s² + 2 s + 100)) with the delay: −90° at low frequency, past −180° after the
  // resonance, −270° and beyond at the top (unwrapped).
  EXPECT_NEAR(d.phase_deg.front(), (-kPi / 2 - std::atan2(0.2, 99.99) - 0.1 * 5e-5) * 180 / kPi,
              1e-9);
  EXPECT_LT(d.phase_deg.back(), -265.0);
  for (std::size_t i = 0; i < d.omega_rad_s.size(); ++i) {
    EXPECT_NEAR(d.magnitude_db[i], 20.0 * std::log10(std::abs(lp.W(d.omega_rad_s[i]))), 1e-9);
    EXPECT_NEAR(d.real[i], lp.W(d.omega_rad_s[i]).real(), 1e-15);
    if (i > 0) {
      EXPECT_LT(std::fabs(d.phase_deg[i] - d.phase_deg[i - 1]), 90.0);
    }
  }
}

/// A plant with ẋ = √x + u, started at x = −1, where its Jacobian is NaN.
class Kink final : public Plant {
 public:
  Kink() : Plant("kink", 1, 1, 1, false) {}

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = std::sqrt(x[0]) + u[0];  // NaN for x < 0
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = -1.0; }
};

TEST(analysisLinearPart, RefusesAPlantThatCannotBeLinearised) {
  const ClosedLoop loop = loop_of(std::make_shared<Kink>(), std::make_shared<IdealGain>(), {});
  const std::string m = config_error_message([&] { linear_part(loop, settings(1.0, 1e-3)); });
  EXPECT_TRUE(has(m, "plant (kink) cannot be linearised at the operating point")) << m;
  EXPECT_TRUE(has(m, "A(0, 0) = ")) << m;
  EXPECT_TRUE(has(m, "nan is not finite")) << m;
}

TEST(analysisLinearPart, RefusesTheContactOpenAtTheOperatingPoint) {
  PantographParams pp;
  pp.v_max_m_s = 0.0;
  pp.initial_state = "rest";  // z = 0: λ = 0, the contact just open
  ClosedLoop loop = loop_of(std::make_shared<Pantograph>(pp), std::make_shared<IdealGain>(), {},
                            relay(200.0, -40.0));
  std::string m = config_error_message([&] { linear_part(loop, settings(1.0, 1e-4)); });
  EXPECT_TRUE(has(m, "plant (pantograph): the contact is open at the operating point")) << m;
  EXPECT_TRUE(has(m, "= 0 N at s = 0 m, t = 0 s must be > 0")) << m;
  // The same plant with the state of its equilibrium, given as the operating point, is in contact.
  pp.initial_state = "equilibrium";
  const auto z = Pantograph(pp).equilibrium(0.0, 0.0);
  analysis::LinearPartOptions at_equilibrium;
  at_equilibrium.plant_state = z;
  EXPECT_NO_THROW(linear_part(loop, settings(1.0, 1e-4), at_equilibrium));
  // A bilateral contact has no such limit.
  pp.initial_state = "rest";
  pp.contact = "bilateral";
  loop.plant = std::make_shared<Pantograph>(pp);
  EXPECT_NO_THROW(linear_part(loop, settings(1.0, 1e-4)));
}

TEST(analysisLinearPart, RefusesASaturationActiveThere) {
  ClosedLoop loop = loop_of(std::make_shared<MassSpringDamper>(), std::make_shared<IdealGain>(), {},
                            relay(1.0, 5.0));
  loop.saturation = Saturation({.lower = -1.0, .upper = 1.0});
  const std::string m = config_error_message([&] { linear_part(loop, settings(1.0, 1e-3)); });
  EXPECT_TRUE(has(m, "the saturation is active at the operating point")) << m;
  EXPECT_TRUE(has(m, "output 5 at t = 0 s with the command 5 is outside [-1, 1]")) << m;
  analysis::LinearPartOptions inside;
  inside.command = 0.5;
  const LinearPart lp = linear_part(loop, settings(1.0, 1e-3), inside);
  // The orbit's centre holds x = r = 0 (σ = 0): the input 0, 1 from either bound; an orbit whose
  // plant input swings further is clipped.
  EXPECT_NEAR(lp.centre_plant_input[0], 0.0, 1e-9);
  EXPECT_NEAR(lp.saturation_margin, 1.0, 1e-9);
  EXPECT_FALSE(analysis::reaches_saturation(lp, 0.99));
  EXPECT_TRUE(analysis::reaches_saturation(lp, 1.01));
  loop.saturation = Saturation(SaturationParams{});
  EXPECT_EQ(linear_part(loop, settings(1.0, 1e-3), inside).saturation_margin,
            std::numeric_limits<double>::infinity());
}

TEST(analysisLinearPart, TheAnalysisNeedsALawOnSigmaWithADescribingFunction) {
  ClosedLoop loop = loop_of(std::make_shared<MassSpringDamper>(), std::make_shared<IdealGain>(), {},
                            std::make_shared<Pi>());
  std::string m = config_error_message([&] { analysis::analyse(loop, settings(1.0, 1e-3)); });
  EXPECT_TRUE(has(m, "controller (pi): acts on the measurement")) << m;
  /// A law on σ that declares no describing function.
  class Bare final : public Controller {
   public:
    Bare() : Controller("bare", 1, 1, 0, 0, ControllerInput::SlidingVariable) {}

   private:
    void do_reset(const ControllerSample&, Span, Span) const override {}
    void do_sample(const ControllerSample& s, Span, ConstSpan, Span u) const override {
      u[0] = -s.sigma[0];
    }
  };
  loop.controller = std::make_shared<Bare>();
  m = config_error_message([&] { analysis::analyse(loop, settings(1.0, 1e-3)); });
  EXPECT_TRUE(has(m, "controller (bare): declares no describing function")) << m;
}

}  // namespace
}  // namespace vsclab
