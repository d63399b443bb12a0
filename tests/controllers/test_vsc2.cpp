// The generalized sub-optimal 2-VSC, eq. (16): extremum detection, parameter validation, and
// finite-time convergence with shrinking extrema on a perturbed double integrator ë = f + v.

#include <gtest/gtest.h>

#include <cmath>

#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/error.h"
#include "vsclab/core/simulator.h"

namespace vsclab {
namespace {

/// ë = f(t) + γ v with |f| ≤ Φ: the second-order sliding dynamics the 2-VSC is designed for.
class PerturbedDoubleIntegrator final : public Plant {
 public:
  PerturbedDoubleIntegrator(double phi, double e0)
      : Plant("double_integrator", 2, 1, 1, false), phi_(phi), e0_(e0) {}

 private:
  void do_derivatives(double t, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = x[1];
    dx[1] = phi_ * std::sin(3.0 * t) + u[0];  // γ = 1
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = e0_, x0[1] = 0.0; }
  double phi_, e0_;
};

struct Vsc2Trace : SignalSink {
  std::vector<double> t, y;
  void begin(const std::vector<std::string>&) override {}
  void row(ConstSpan v) override {
    t.push_back(v[0]), y.push_back(v[3]);
  }  // columns t, reference, y_measured, y
  void end() override {}
};

Vsc2Trace simulate(double h, double t_end, double V, double beta, double phi) {
  ClosedLoop loop;
  loop.plant = std::make_shared<PerturbedDoubleIntegrator>(phi, 1.0);
  loop.actuator = std::make_shared<IdealGain>();
  loop.controller = std::make_shared<Suboptimal2Vsc>(Suboptimal2VscParams{V, beta});
  RunSettings rs;
  rs.t_end_s = t_end;
  rs.step_s = h;
  rs.record_aux = false;
  Vsc2Trace tr;
  EXPECT_TRUE(Simulator(loop, rs).run(&tr).ok);
  return tr;
}

/// |e| at the local extrema of a sampled signal. At the end of each deceleration phase the
/// sampled law produces a minimum and, one or two samples later, a maximum higher by O(h²·V)
/// (the switch waits for the first difference to change sign); such extrema closer than
/// `merge` samples are one extremum of the continuous-time trajectory, and the larger is kept.
std::vector<std::pair<double, double>> extrema(const Vsc2Trace& tr, std::size_t merge = 10) {
  std::vector<std::pair<double, double>> out;
  std::size_t last = 0;
  for (std::size_t k = 1; k + 1 < tr.y.size(); ++k) {
    if (!((tr.y[k] - tr.y[k - 1]) * (tr.y[k + 1] - tr.y[k]) < 0)) continue;
    if (!out.empty() && k - last < merge)
      out.back().second = std::max(out.back().second, std::fabs(tr.y[k]));
    else
      out.emplace_back(tr.t[k], std::fabs(tr.y[k]));
    last = k;
  }
  return out;
}

TEST(Vsc2, ValidatesVAndBeta) {
  for (double beta : {0.5, 1.0, 1.2, 0.3, std::nan("")}) {
    try {
      Suboptimal2Vsc c({3000.0, beta});
      FAIL() << "beta = " << beta << " was accepted";
    } catch (const ParamError& e) {
      EXPECT_EQ(e.key(), "beta");
      EXPECT_NE(std::string(e.what()).find("must be in (0.5, 1)"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(Suboptimal2Vsc({0.0, 0.9}), ParamError);
  EXPECT_THROW(Suboptimal2Vsc({-1.0, 0.9}), ParamError);
  EXPECT_NO_THROW(Suboptimal2Vsc({1.0, 0.51}));
}

TEST(Vsc2, ExtremumSurvivesAnExactlyZeroDifference) {
  const Suboptimal2Vsc c({10.0, 0.9});
  double mem[3];
  double x[1];
  const double ref[] = {0.0};
  auto sample = [&](double e) {
    const double y[] = {e};  // sigma = y - r = e (the default surface)
    double u[1];
    c.sample({0.0, 1e-3, y, ref, y}, mem, ConstSpan(x, 0), u);
    return u[0];
  };
  const double y0[] = {0.0};
  c.reset({0.0, 1e-3, y0, ref, y0}, mem, Span(x, 0));
  EXPECT_EQ(mem[1], 0.0);  // e_M starts at e(0)
  sample(0.0);
  sample(1.0);
  sample(2.0);
  sample(2.0);  // zero difference: must not hide the maximum
  EXPECT_EQ(mem[1], 0.0);
  const double u = sample(1.5);  // falling now: the maximum 2 is the new e_M
  EXPECT_EQ(mem[1], 2.0);
  EXPECT_EQ(u, 10.0);             // v = −V sgn(e − β e_M) = −10 sgn(1.5 − 1.8) = +10
  EXPECT_EQ(sample(1.9), -10.0);  // rising again: 1.5 was a minimum, e − β e_M = 1.9 − 1.35 > 0
}

TEST(Vsc2, FiniteTimeConvergenceWithShrinkingExtrema) {
  const double phi = 1.0, beta = 0.8;
  const double V = 2.0 * phi / (2 * beta - 1);  // twice the sufficient V > Φ/(γ(2β − 1))
  const Vsc2Trace tr = simulate(1e-4, 6.0, V, beta, phi);
  const auto ex = extrema(tr);
  ASSERT_GT(ex.size(), 5u);
  // Extrema shrink monotonically while they are well above the sampling boundary layer.
  std::size_t checked = 0;
  for (std::size_t i = 1; i < ex.size() && ex[i].second > 1e-4; ++i, ++checked)
    EXPECT_LT(ex[i].second, ex[i - 1].second) << "extremum " << i << " at t = " << ex[i].first;
  EXPECT_GE(checked, 3u);
  // Finite time: after a few seconds the error sits in an O(h²) band.
  double band = 0.0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] > 4.0) band = std::max(band, std::fabs(tr.y[k]));
  EXPECT_LT(band, 1e-5);
}

TEST(Vsc2, BoundaryLayerIsSecondOrderInTheSamplingStep) {
  // Real second-order sliding: |σ| ≤ K0 τ² (eq. 13), so halving h divides the band by ~4.
  const double phi = 1.0, beta = 0.8, V = 2.0 * phi / (2 * beta - 1);
  auto band = [&](double h) {
    const Vsc2Trace tr = simulate(h, 6.0, V, beta, phi);
    double b = 0.0;
    for (std::size_t k = 0; k < tr.t.size(); ++k)
      if (tr.t[k] > 4.0) b = std::max(b, std::fabs(tr.y[k]));
    return b;
  };
  const double b1 = band(4e-4), b2 = band(2e-4), b3 = band(1e-4);
  EXPECT_GT(b1 / b2, 3.0);
  EXPECT_LT(b1 / b2, 5.5);
  EXPECT_GT(b2 / b3, 3.0);
  EXPECT_LT(b2 / b3, 5.5);
}

}  // namespace
}  // namespace vsclab
