// First-order SMC on ẋ = d(t) + u with |d| ≤ D: reaching within the analytic bound
// |x0| / (K − D), then chattering with an amplitude of order (K + D) h that halves with h.

#include <gtest/gtest.h>

#include <cmath>

#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

class PerturbedIntegrator final : public Plant {
 public:
  PerturbedIntegrator(double d, double x0)
      : Plant("integrator_plant", 1, 1, 1, false), d_(d), x0_(x0) {}

 private:
  void do_derivatives(double t, ConstSpan, ConstSpan u, Span dx) const override {
    dx[0] = d_ * std::sin(5.0 * t) + u[0];
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = x0_; }
  double d_, x0_;
};

struct Trace : SignalSink {
  std::vector<double> t, y;
  void begin(const std::vector<std::string>&) override {}
  void row(ConstSpan v) override { t.push_back(v[0]), y.push_back(v[3]); }
  void end() override {}
};

Trace run(double h, double K, double D, double x0, double t_end) {
  ClosedLoop loop;
  loop.plant = std::make_shared<PerturbedIntegrator>(D, x0);
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{K, 0.0, 0.0});
  RunSettings rs;
  rs.t_end_s = t_end;
  rs.step_s = h;
  rs.record_aux = false;
  Trace tr;
  EXPECT_TRUE(Simulator(loop, rs).run(&tr).ok);
  return tr;
}

TEST(FirstOrderSmc, ReachesWithinTheAnalyticBoundThenChattersWithAmplitudeProportionalToH) {
  const double K = 3.0, D = 1.0, x0 = 2.0;
  const double bound = x0 / (K - D);  // d|x|/dt ≤ −(K − D) until the first crossing
  auto reach_and_band = [&](double h) {
    const Trace tr = run(h, K, D, x0, 3.0);
    double t_reach = -1.0, band = 0.0;
    for (std::size_t k = 1; k < tr.y.size(); ++k) {
      if (t_reach < 0 && tr.y[k] * tr.y[k - 1] <= 0) t_reach = tr.t[k];
      if (tr.t[k] > bound + 0.5) band = std::max(band, std::fabs(tr.y[k]));
    }
    return std::make_pair(t_reach, band);
  };
  const auto [t1, b1] = reach_and_band(1e-3);
  const auto [t2, b2] = reach_and_band(5e-4);
  EXPECT_GT(t1, 0.0);
  EXPECT_LE(t1, bound + 1e-3);
  EXPECT_GE(t1, x0 / (K + D) - 1e-3);  // and not faster than the largest possible slope
  EXPECT_LE(b1, (K + D) * 1e-3);       // one sample of the largest slope
  EXPECT_LE(b2, (K + D) * 5e-4);
  EXPECT_GT(b1, 0.2 * (K - D) * 1e-3);  // it does chatter: the band is O(h), not smaller
  EXPECT_NEAR(b1 / b2, 2.0, 0.5);       // first-order sliding accuracy
}

TEST(FirstOrderSmc, BoundaryLayerGivesAContinuousLaw) {
  const FirstOrderSmc c({10.0, 2.0, -5.0});
  const double ref[] = {100.0};
  auto u_of = [&](double y_meas) {
    const double y[] = {y_meas}, sigma[] = {y_meas - ref[0]};  // the default surface
    double u[1];
    c.sample({0.0, 1e-4, y, ref, sigma}, Span(), ConstSpan(), u);
    return u[0];
  };
  EXPECT_DOUBLE_EQ(u_of(101.0), -5.0 - 10.0 * 0.5);
  EXPECT_DOUBLE_EQ(u_of(90.0), -5.0 + 10.0);
  EXPECT_DOUBLE_EQ(u_of(100.0), -5.0);
  EXPECT_THROW(FirstOrderSmc({0.0, 0.0, 0.0}), ParamError);
  EXPECT_THROW(FirstOrderSmc({1.0, -1.0, 0.0}), ParamError);
}

}  // namespace
}  // namespace vsclab
