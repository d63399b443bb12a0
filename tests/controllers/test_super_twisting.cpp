// Super-twisting on ẋ = d(t) + u with |ḋ| ≤ C: finite-time convergence and an O(h²) band.

#include <gtest/gtest.h>

#include <cmath>

#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

class DriftingIntegrator final : public Plant {
 public:
  explicit DriftingIntegrator(double a) : Plant("integrator_plant", 1, 1, 1, false), a_(a) {}

 private:
  // d(t) = a sin(2t) + 0.5 a: |ḋ| ≤ 2a, and a non-zero mean the integral term must take over.
  void do_derivatives(double t, ConstSpan, ConstSpan u, Span dx) const override {
    dx[0] = a_ * std::sin(2.0 * t) + 0.5 * a_ + u[0];
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = 1.0; }
  double a_;
};

double band_after(double h, double t_from, double* t_first_small = nullptr) {
  const double a = 1.0, C = 2.0 * a;
  ClosedLoop loop;
  loop.plant = std::make_shared<DriftingIntegrator>(a);
  loop.actuator = std::make_shared<IdealGain>();
  SuperTwistingParams p;
  p.C = C;
  p.u0 = 0.0;
  loop.controller = std::make_shared<SuperTwisting>(p);
  RunSettings rs;
  rs.t_end_s = 8.0;
  rs.step_s = h;
  rs.record_aux = false;
  struct Sink : SignalSink {
    double from, band = 0.0, first_small = -1.0;
    void begin(const std::vector<std::string>&) override {}
    void row(ConstSpan v) override {
      if (first_small < 0 && std::fabs(v[3]) < 1e-3) first_small = v[0];
      if (v[0] >= from) band = std::max(band, std::fabs(v[3]));
    }
    void end() override {}
  } sink;
  sink.from = t_from;
  EXPECT_TRUE(Simulator(loop, rs).run(&sink).ok);
  if (t_first_small) *t_first_small = sink.first_small;
  return sink.band;
}

TEST(SuperTwisting, DefaultGainsFollowTheUsualRule) {
  SuperTwistingParams p;
  p.C = 4.0;
  const SuperTwisting st(p);
  EXPECT_DOUBLE_EQ(st.lambda(), 1.5 * 2.0);
  EXPECT_DOUBLE_EQ(st.alpha(), 1.1 * 4.0);
  p.lambda = 7.0;
  EXPECT_DOUBLE_EQ(SuperTwisting(p).lambda(), 7.0);
  p.C = -1.0;
  EXPECT_THROW(SuperTwisting{p}, ParamError);
}

TEST(SuperTwisting, ConvergesInFiniteTimeDespiteTheDisturbance) {
  double t_small = -1.0;
  const double band = band_after(1e-4, 5.0, &t_small);
  EXPECT_GT(t_small, 0.0);
  EXPECT_LT(t_small, 4.0);  // reached |x| < 1e-3 well before the end
  EXPECT_LT(band, 1e-5);    // and stays in an O(h²) neighbourhood, not an O(h) one
}

TEST(SuperTwisting, BandIsSecondOrderInTheSamplingStep) {
  const double b1 = band_after(4e-4, 5.0), b2 = band_after(2e-4, 5.0), b3 = band_after(1e-4, 5.0);
  EXPECT_GT(b1 / b2, 2.8);
  EXPECT_LT(b1 / b2, 5.5);
  EXPECT_GT(b2 / b3, 2.8);
  EXPECT_LT(b2 / b3, 5.5);
}

}  // namespace
}  // namespace vsclab
