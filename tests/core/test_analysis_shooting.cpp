// The monodromy matrix of the sampled loop's periodic orbit found by shooting
// (analysis/sampled_shooting.h) against the multipliers of the simulated P-sample map: the
// linear part integrated by RK4 (10 steps per sample) with the law's own sample() every T, the
// map's fixed point found by Newton's method on the simulated map and its Jacobian by central
// differences of the whole map. Nothing of sampled_shooting.cpp is used on the simulated side
// (docs/chattering.md, section 6, "The monodromy matrix by shooting").

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "analysis_support.h"
#include "return_map_support.h"
#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/predictions.h"
#include "vsclab/core/analysis/sampled_shooting.h"
#include "vsclab/core/surfaces/linear_surface.h"
#include "vsclab/plants/double_integrator.h"

namespace vsclab {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The sampled loop, simulated: z = (x, the law's memory) over P samples.
class SimulatedSampledLoop {
 public:
  SimulatedSampledLoop(const analysis::LinearPart& lp, const Controller& law, int period,
                       std::int64_t k0)
      : A_(lp.to_outputs.A),
        B_(lp.to_outputs.B.col(0)),
        C_(lp.to_sigma.C.row(0)),
        law_(law),
        T_(lp.sample_period_s),
        P_(period),
        k0_(k0) {}

  VectorXd map(const VectorXd& z0) const {
    const Eigen::Index n = A_.rows();
    VectorXd x = z0.head(n);
    std::vector<double> memory(z0.data() + n, z0.data() + z0.size());
    const double zero = 0.0;
    for (int j = 0; j < P_; ++j) {
      double sigma = C_.dot(x), u = 0.0;
      const ControllerSample cs{static_cast<double>(k0_ + j) * T_, T_, ConstSpan(&sigma, 1),
                                ConstSpan(&zero, 1), ConstSpan(&sigma, 1)};
      law_.sample(cs, Span(memory), ConstSpan(), Span(&u, 1));
      for (int i = 0; i < 10; ++i) x = rk4(x, u, T_ / 10.0);
    }
    VectorXd z(z0.size());
    z.head(n) = x;
    for (std::size_t i = 0; i < memory.size(); ++i) z[n + static_cast<Eigen::Index>(i)] = memory[i];
    return z;
  }

 private:
  VectorXd rk4(const VectorXd& x, double u, double h) const { return rk4_step(A_, B_, x, u, h); }
  MatrixXd A_;
  VectorXd B_;
  Eigen::RowVectorXd C_;
  const Controller& law_;
  double T_;
  int P_;
  std::int64_t k0_;
};

TEST(analysisShooting, SuperTwistingBehindALagAgainstTheSimulatedMap) {
  // Super-twisting (C = 2) → lag 0.01 s → double integrator, σ = x2 + 1.5 x1, sampled and
  // integrated at T = 1e-4 s (docs/chattering.md §7 has the same loop at 1e-5 s).
  ClosedLoop loop;
  loop.plant = std::make_shared<DoubleIntegrator>(DoubleIntegratorParams{.x0 = {0.1, 0.0}});
  loop.actuator = std::make_shared<IdealGain>();
  loop.filters = {std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = 0.01})};
  loop.controller = std::make_shared<SuperTwisting>(SuperTwistingParams{.C = 2.0, .u0 = 0.0});
  loop.surface = std::make_shared<LinearSurface>(LinearSurfaceParams{.c = {1.5, 1.0}});
  const analysis::Predictions p = analysis::analyse(loop, settings(1.0, 1e-4));
  ASSERT_EQ(p.harmonic_balance.size(), 1u);
  const analysis::Oscillation& hb = p.harmonic_balance.front();
  ASSERT_TRUE(hb.shooting.has_value());
  const analysis::SampledShooting& o = *hb.shooting;
  EXPECT_LT(std::fabs(o.frequency_hz / hb.frequency_hz - 1.0), 0.02);
  fmt::print(
      "super-twisting at T = 1e-4 s: HB {:.6g} Hz, shooting P = {} ({} oscillations) "
      "{:.6g} Hz, rho {:.9f}, rate {:+.5g} 1/s\n",
      hb.frequency_hz, o.period_samples, o.oscillations, o.frequency_hz, o.spectral_radius,
      o.growth_rate_per_s);
  // The simulated map's own fixed point, from the shooting's, and its multipliers.
  const SimulatedSampledLoop sim(p.linear, *loop.controller, o.period_samples, 0);
  const std::vector<double> fd = simulated_moduli(
      "super-twisting", [&](const VectorXd& z) { return sim.map(z); }, o.state);
  const std::vector<double> exact = moduli(o.monodromy);
  fmt::print("  rho {:.9f} (monodromy) {:.9f} (finite differences)\n", exact.front(), fd.front());
  ASSERT_EQ(fd.size(), exact.size());
  for (std::size_t i = 0; i < fd.size(); ++i) EXPECT_NEAR(exact[i], fd[i], 1e-6) << i;
  // w' = w − Tα sgn σ on a locked pattern: the multiplier 1 exactly; the others inside.
  EXPECT_TRUE(o.neutral);
  EXPECT_FALSE(o.stable);
  EXPECT_LT(o.second_radius, 0.99);
  EXPECT_DOUBLE_EQ(o.growth_rate_per_s,
                   std::log(o.spectral_radius) / (o.period_samples * p.linear.sample_period_s));
}

}  // namespace
}  // namespace vsclab
