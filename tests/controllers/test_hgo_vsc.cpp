// High-gain observer of the HGO-VSC: the derivative estimates of a known smooth signal converge
// as ε shrinks (error O(ε)); gains and sliding coefficients follow their definitions.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vsclab/controllers/hgo_vsc.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

/// Output y = sin(ω t) from a free oscillator; the input is ignored.
class Oscillator final : public Plant {
 public:
  explicit Oscillator(double w) : Plant("oscillator", 2, 1, 1, false), w_(w) {}

 private:
  void do_derivatives(double, ConstSpan x, ConstSpan, Span dx) const override {
    dx[0] = w_ * x[1], dx[1] = -w_ * x[0];
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = 0.0, x0[1] = 1.0; }
  double w_;
};

/// max over t ∈ [1, 3] s of |ê_i − e^(i−1)| for i = 1, 2, 3.
std::array<double, 3> estimate_errors(double eps) {
  const double w = 2.0;
  ClosedLoop loop;
  loop.plant = std::make_shared<Oscillator>(w);
  loop.actuator = std::make_shared<IdealGain>();
  HgoVscParams p;  // ρ = 3 with the pantograph study's poles and gains
  p.order = 3;
  p.sliding_poles = {-60.0, -60.0};
  p.K = 200.0;
  p.u0 = -40.0;
  p.epsilon_s = eps;
  loop.controller = std::make_shared<HgoVsc>(p);
  RunSettings rs;
  rs.t_end_s = 3.0;
  rs.step_s = 1e-6;
  rs.decimation = 100;
  rs.record_states = true;
  rs.record_aux = false;
  struct Sink : SignalSink {
    std::size_t col = 0;
    double w = 2.0;
    std::array<double, 3> err{0, 0, 0};
    void begin(const std::vector<std::string>& c) override {
      col = std::find(c.begin(), c.end(), "controller.e_hat1") - c.begin();
    }
    void row(ConstSpan v) override {
      if (v[0] < 1.0) return;
      const double t = v[0];
      const double exact[] = {std::sin(w * t), w * std::cos(w * t), -w * w * std::sin(w * t)};
      for (int i = 0; i < 3; ++i) err[i] = std::max(err[i], std::fabs(v[col + i] - exact[i]));
    }
    void end() override {}
  } sink;
  const Simulator sim(loop, rs);
  EXPECT_TRUE(sim.run(&sink).ok);
  return sink.err;
}

// (Its own suite: CI's sanitizer stage runs it and leaves out the simulations of HgoVsc,
// whose lines other suites reach; docs/development.md.)
TEST(HgoVscParams, GainsAndSlidingCoefficients) {
  HgoVscParams p;
  p.order = 3;
  p.epsilon_s = 0.1;
  p.sliding_poles = {-2.0, -3.0};
  const HgoVsc c(p);
  ASSERT_EQ(c.observer_gains().size(), 3u);
  EXPECT_NEAR(c.observer_gains()[0], 3.0 / 0.1, 1e-9);  // binomial α = (3, 3, 1)
  EXPECT_NEAR(c.observer_gains()[1], 3.0 / 0.01, 1e-9);
  EXPECT_NEAR(c.observer_gains()[2], 1.0 / 0.001, 1e-6);
  ASSERT_EQ(c.sliding_coefficients().size(), 2u);
  EXPECT_NEAR(c.sliding_coefficients()[0], 6.0,
              1e-12);  // (s + 2)(s + 3) = s² + 5 s + 6: c1 = 6, c2 = 5
  EXPECT_NEAR(c.sliding_coefficients()[1], 5.0, 1e-12);
  p.sliding_poles = {-1.0};
  try {
    const HgoVsc c1(p);
    ADD_FAILURE() << "one sliding pole accepted for order 3";
  } catch (const ParamError& e) {  // ρ − 1 = 2 poles needed
    EXPECT_NE(std::string(e.what()).find("must have 2 entries for order = 3"), std::string::npos)
        << e.what();
  }
  p.sliding_poles = {-1.0, 1.0};
  EXPECT_THROW(HgoVsc{p}, ParamError);  // a pole in the right half-plane
}

TEST(HgoVsc, DerivativeEstimatesConvergeAsEpsilonShrinks) {
  // Measured every h = 1e-6 s (held in between): ε well above h, the observer's own error O(ε)
  // dominates.
  const auto e1 = estimate_errors(1e-1), e2 = estimate_errors(1e-2), e3 = estimate_errors(1e-3);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("estimate of derivative " + std::to_string(i));
    EXPECT_LT(e2[i], e1[i] / 5.0);  // O(ε): ×10 smaller ε, ≥ ×5 smaller error
    EXPECT_LT(e3[i], e2[i] / 5.0);
  }
  // Linear HGO theory: the error of e_hat3 is about 3 eps |e'''| = 3e-3 * 8 = 0.024 here (0.6 % of
  // the second derivative's amplitude 4); allow twice that.
  EXPECT_LT(e3[2], 0.05);
}

TEST(HgoVsc, TooSmallAnEpsilonForTheSamplePeriodDegradesTheEstimates) {
  // The held measurement is off by up to ω h; the observer amplifies that by 1/ε^(i−1), so for a
  // fixed sample period there is a best ε: the trade-off that makes the HGO-VSC need tiny steps.
  const auto good = estimate_errors(1e-3), too_small = estimate_errors(1e-4);
  EXPECT_GT(too_small[2], 5.0 * good[2]);
}

TEST(HgoVsc, EstimateClippingProtectsTheLawFromPeaking) {
  HgoVscParams p;
  p.order = 2;
  p.sliding_poles = {-1.0};
  p.estimate_bounds = {1.0, 1.0};
  p.K = 5.0;
  p.mu = 10.0;
  p.u0 = 0.0;
  const HgoVsc c(p);
  const double x[] = {100.0, -1e6};  // a peaking estimate
  const double y[] = {0.0}, r[] = {0.0};
  double u[1];
  c.sample({0.0, 1e-3, y, r, {}}, Span(), x, u);             // a law on the measurement: no sigma
  EXPECT_DOUBLE_EQ(u[0], -5.0 * (-1.0 + 1.0 * 1.0) / 10.0);  // σ̂ = clip(ê2) + c1 clip(ê1) = −1 + 1
}

}  // namespace
}  // namespace vsclab
