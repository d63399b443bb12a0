// The orbital stability of the exact relay orbit (analysis/relay_stability.h) against the
// multipliers of the first-return map measured by simulation: the loop ẋ = A x + B u(t − τ)
// integrated by RK4 with the relay's switching instants located by bisection, the map's
// fixed point found by Newton's method on the simulated map, and its Jacobian by central
// differences. Nothing of relay_stability.cpp is used on the simulated side (docs/chattering.md,
// section 4, "Orbital stability from the exact orbit").

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <vector>

#include "analysis_support.h"
#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/analysis/harmonic_balance.h"
#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/lprs.h"
#include "vsclab/core/analysis/predictions.h"
#include "vsclab/core/analysis/relay_stability.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/plants/mass_spring_damper.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The relay loop of a linear part, simulated: u = ±c applied τ after σ crosses ±b.
class SimulatedRelay {
 public:
  SimulatedRelay(const StateSpace& ss, double c, double tau, double steps_per_half_period,
                 double theta)
      : A_(ss.A),
        B_(ss.B.col(0)),
        C_(ss.C.row(0)),
        c_(c),
        tau_(tau),
        h_(theta / steps_per_half_period) {}

  /// From x on the section (σ rising through 0, the relay deciding −c): +c for τ, then −c
  /// until σ falls through 0; the state there, mirrored.
  VectorXd first_return(const VectorXd& x) const {
    VectorXd y = x;
    for (double left = tau_; left > 0.0; left -= h_) y = rk4(y, c_, std::min(h_, left));
    for (int k = 0; k < 10'000'000; ++k) {
      const VectorXd next = rk4(y, -c_, h_);
      if (C_.dot(y) > 0.0 && C_.dot(next) <= 0.0) return -crossing(y);
      y = next;
    }
    ADD_FAILURE() << "no switching";
    return y;
  }

 private:
  VectorXd rk4(const VectorXd& x, double u, double h) const {
    auto f = [&](const VectorXd& z) -> VectorXd { return A_ * z + B_ * u; };
    const VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                   k4 = f(x + h * k3);
    return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  /// The state where σ reaches 0 within the step from y (bisection on the step length).
  VectorXd crossing(const VectorXd& y) const {
    double lo = 0.0, hi = h_;
    for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (C_.dot(rk4(y, -c_, mid)) > 0.0 ? lo : hi) = mid;
    }
    return rk4(y, -c_, hi);
  }
  MatrixXd A_;
  VectorXd B_;
  Eigen::RowVectorXd C_;
  double c_, tau_, h_;
};

/// Central differences of the map at x, the step of each coordinate relative to its size (the
/// states differ by orders of magnitude: N, m, m/s).
MatrixXd jacobian(const SimulatedRelay& s, const VectorXd& x, double rel) {
  MatrixXd J(x.size(), x.size());
  const double floor = 1e-6 * x.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double delta = rel * std::max(std::fabs(x[j]), floor);
    VectorXd p = x, m = x;
    p[j] += delta, m[j] -= delta;
    J.col(j) = (s.first_return(p) - s.first_return(m)) / (2.0 * delta);
  }
  return J;
}

std::vector<double> moduli(const MatrixXd& J) {
  const Eigen::VectorXcd mu = J.eigenvalues();
  std::vector<double> m;
  for (const auto& z : mu) m.push_back(std::abs(z));
  std::sort(m.rbegin(), m.rend());
  return m;
}

/// The simulated map's multipliers at its own fixed point, found by Newton's method from the
/// predicted section state, against relay_orbit_stability at the LPRS orbit.
void check_against_simulation(const std::string& name, const analysis::LinearPart& lp, double c) {
  const std::vector<analysis::RelayOscillation> orbits = analysis::lprs(lp, c);
  ASSERT_FALSE(orbits.empty()) << name;
  for (const analysis::RelayOscillation& o : orbits) {
    const double theta = std::numbers::pi / o.omega_rad_s;
    const analysis::RelayOrbitStability st =
        analysis::relay_orbit_stability(lp.to_sigma, o.omega_rad_s, c, lp.delay_s);
    const SimulatedRelay sim(lp.to_sigma, c, lp.delay_s, 10000.0, theta);
    VectorXd x = st.section_state;
    const double delta = 1e-5;  // relative: the map's rounding (~1e-12) over δ stays ≪ 1e-6
    const auto I = MatrixXd::Identity(x.size(), x.size());
    for (int it = 0; it < 4; ++it)  // Newton on P(x) − x = 0 (P − I is invertible off ρ = 1)
      x -= (jacobian(sim, x, delta) - I).fullPivLu().solve(sim.first_return(x) - x);
    EXPECT_LT((sim.first_return(x) - x).norm(), 1e-9 * x.norm()) << name;
    const std::vector<double> fd = moduli(jacobian(sim, x, delta));
    const std::vector<double> exact = moduli(st.jacobian);
    fmt::print(
        "{} at {:.6g} Hz: rho {:.9f} (Poincare map) {:.9f} (finite differences), "
        "rate {:+.5g} 1/s\n",
        name, o.frequency_hz, st.spectral_radius, fd.front(), st.growth_rate_per_s);
    EXPECT_NEAR(st.spectral_radius, fd.front(), 1e-6) << name;
    for (std::size_t i = 0; i < fd.size(); ++i) EXPECT_NEAR(exact[i], fd[i], 1e-6) << name << i;
    EXPECT_NEAR(o.spectral_radius, st.spectral_radius, 1e-12);
    EXPECT_DOUBLE_EQ(st.growth_rate_per_s, std::log(st.spectral_radius) / theta);
  }
}

TEST(analysisPoincare, RelayThroughALagAndAResonanceIsStable) {
  // relay K = 1 → lag 0.1 s → ẍ + 2ẋ + 100x = u, σ = x, h = 1e-4 (the delay 5e-5 s).
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(MassSpringDamperParams{.x0_m = 0.01});
  loop.actuator = std::make_shared<IdealGain>();
  loop.filters = {std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = 0.1})};
  loop.controller = std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = 1.0, .u0 = 0.0});
  loop.surface = std::make_shared<ErrorSurface>();
  const analysis::LinearPart lp = analysis::linear_part(loop, settings(1.0, 1e-4));
  check_against_simulation("relay, lag, msd", lp, 1.0);
  EXPECT_TRUE(analysis::lprs(lp, 1.0).front().orbitally_stable);
}

/// The relay (K = 3000 N/s about 0) → integrator → lag 0.1 s → wire actuator → f_c ≤ 0 →
/// pantograph frozen at mid-span, h = 1e-4 s (issue #24's example).
struct RelayIntegratorPantograph {
  ClosedLoop loop;
  RunSettings run = settings(1.0, 1e-4);
  RelayIntegratorPantograph() {
    PantographParams pp;
    pp.v_max_m_s = 0.0;
    pp.s0_m = 30.0;
    loop.plant = std::make_shared<Pantograph>(pp);
    loop.actuator = std::make_shared<SecondOrderActuator>(
        SecondOrderActuatorParams{.omega_n_rad_s = 508.0354, .zeta = 0.1772});  // eq. (6)
    loop.filters = {std::make_shared<Integrator>(IntegratorParams{.initial_output = -40.0}),
                    std::make_shared<FirstOrderLag>(
                        FirstOrderLagParams{.tau_s = 0.1, .initial_output = -40.0})};
    loop.controller = std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = 3000.0, .u0 = 0.0});
    loop.saturation = Saturation({.upper = 0.0});
    loop.surface = std::make_shared<ErrorSurface>();
    run.reference = 100.0;
  }
};

TEST(analysisPoincare, RelayIntegratorPantographAgainstSimulation) {
  // Two orbits: ≈ 0.88 Hz (stable) and ≈ 10.3 Hz, which Loeb's criterion calls stable and the
  // exact map finds slowly unstable (ρ ≈ 1.0009).
  const RelayIntegratorPantograph c;
  analysis::AnalysisOptions o;
  o.sampled = false;
  const analysis::Predictions p = analysis::analyse(c.loop, c.run, o);
  check_against_simulation("relay, integrator, lag, wire actuator, pantograph", p.linear, 3000.0);
  ASSERT_EQ(p.lprs.size(), 2u);
  const analysis::RelayOscillation& fast = p.lprs[1];
  EXPECT_GT(fast.frequency_hz, 5.0);
  EXPECT_FALSE(fast.orbitally_stable);
  EXPECT_TRUE(p.lprs[0].orbitally_stable);
  const analysis::Oscillation* hb = nullptr;
  for (const auto& h : p.harmonic_balance)
    if (std::fabs(h.frequency_hz / fast.frequency_hz - 1.0) < 0.2) hb = &h;  // 11.4 Hz
  ASSERT_NE(hb, nullptr);
  EXPECT_TRUE(hb->stable);  // Loeb's verdict, which the exact map contradicts
}

}  // namespace
}  // namespace vsclab
