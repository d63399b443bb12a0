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
#include "return_map_support.h"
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
  VectorXd first_return(const VectorXd& x) const { return -half(x, c_, -c_, true); }

  /// The period of the levels c1, c2 about the centre (an asymmetric orbit): from x where σ
  /// rises through 0 (deciding c2) to where it rises through 0 again.
  VectorXd period(const VectorXd& x, double c1, double c2) const {
    return half(half(x, c1, c2, true), c2, c1, false);
  }

 private:
  /// `held` for τ, then `next` until σ falls (rises) through 0: the state there.
  VectorXd half(const VectorXd& x, double held, double next, bool falling) const {
    VectorXd y = x;
    for (double left = tau_; left > 0.0; left -= h_) y = rk4(y, held, std::min(h_, left));
    auto beyond = [&](const VectorXd& z) { return falling ? C_.dot(z) <= 0.0 : C_.dot(z) >= 0.0; };
    for (int k = 0; k < 10'000'000; ++k) {
      const VectorXd ahead = rk4(y, next, h_);
      if (!beyond(y) && beyond(ahead)) return crossing(y, next, beyond);
      y = ahead;
    }
    ADD_FAILURE() << "no switching";
    return y;
  }

 private:
  VectorXd rk4(const VectorXd& x, double u, double h) const { return rk4_step(A_, B_, x, u, h); }
  /// The state where σ reaches 0 within the step from y (bisection on the step length).
  template <typename Beyond>
  VectorXd crossing(const VectorXd& y, double u, const Beyond& beyond) const {
    double lo = 0.0, hi = h_;
    for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (mid == lo || mid == hi) break;
      (beyond(rk4(y, u, mid)) ? hi : lo) = mid;
    }
    return rk4(y, u, hi);
  }
  MatrixXd A_;
  VectorXd B_;
  Eigen::RowVectorXd C_;
  double c_, tau_, h_;
};

/// The simulated map's multipliers at its own fixed point against relay_orbit_stability at the
/// LPRS orbit.
void check_against_simulation(const std::string& name, const analysis::LinearPart& lp, double c) {
  const std::vector<analysis::RelayOscillation> orbits = analysis::lprs(lp, c);
  ASSERT_FALSE(orbits.empty()) << name;
  for (const analysis::RelayOscillation& o : orbits) {
    const double theta = std::numbers::pi / o.omega_rad_s;
    const analysis::RelayOrbitStability st =
        analysis::relay_orbit_stability(lp.to_sigma, o.omega_rad_s, c, lp.delay_s);
    const SimulatedRelay sim(lp.to_sigma, c, lp.delay_s, 10000.0, theta);
    const std::vector<double> fd = simulated_moduli(
        name, [&](const VectorXd& x) { return sim.first_return(x); }, st.section_state);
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

/// The relay K about u0 = 0 → lag 0.1 s → ẍ + 2ẋ + 100x = u, σ = x − r.
ClosedLoop relay_lag_msd(double K) {
  ClosedLoop loop;
  loop.plant = std::make_shared<MassSpringDamper>(MassSpringDamperParams{.x0_m = 0.01});
  loop.actuator = std::make_shared<IdealGain>();
  loop.filters = {std::make_shared<FirstOrderLag>(FirstOrderLagParams{.tau_s = 0.1})};
  loop.controller = std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = K, .u0 = 0.0});
  loop.surface = std::make_shared<ErrorSurface>();
  return loop;
}

TEST(analysisPoincare, RelayThroughALagAndAResonanceIsStable) {
  // relay K = 1 → lag 0.1 s → ẍ + 2ẋ + 100x = u, σ = x, h = 1e-4 (the delay 5e-5 s).
  const ClosedLoop loop = relay_lag_msd(1.0);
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

TEST(analysisPoincare, LongRunsMatchTheVerdicts) {
  // The long run of the loop with the delay (relay_long_run.h), its switching instants not
  // locked to samples, from each orbit perturbed by 1e-3: the slow orbit (ρ ≈ 0.54) is
  // returned to, the fast one (ρ ≈ 1.0009, which the sampled relay's 300 s run does not
  // leave: docs/chattering.md section 11) is left.
  const RelayIntegratorPantograph c;
  analysis::AnalysisOptions o;
  o.sampled = false;
  o.long_run = true;
  const analysis::Predictions p = analysis::analyse(c.loop, c.run, o);
  ASSERT_EQ(p.lprs.size(), 2u);
  for (const analysis::RelayOscillation& orbit : p.lprs) {
    ASSERT_TRUE(orbit.long_run.has_value());
    const analysis::RelayLongRun& r = *orbit.long_run;
    fmt::print(
        "{:.6g} Hz, rho {:.6f}: {} s, deviation {:.3g} -> {:.3g} (largest {:.3g}), left "
        "after {} s: {}\n",
        orbit.frequency_hz, orbit.spectral_radius, r.duration_s, r.initial_deviation,
        r.final_deviation, r.largest_deviation, r.left_after_s, r.stays ? "stays" : "leaves");
    EXPECT_EQ(r.stays, orbit.orbitally_stable) << orbit.frequency_hz;
  }
  EXPECT_TRUE(p.lprs[0].long_run->stays);
  EXPECT_FALSE(p.lprs[1].long_run->stays);
  EXPECT_GT(p.lprs[1].long_run->largest_deviation, 0.1);  // e^6 × 1e-3 by the linear map
}

TEST(analysisPoincare, AsymmetricRelayOrbitAgainstSimulation) {
  // The relay K = 12 about u0 = 0 → lag 0.1 s → ẍ + 2ẋ + 100x = u held at x = 0.1 m, which needs
  // k x = 10 N: about the centre the levels are 2 and −22, held for unequal times
  // (docs/chattering.md, section 5). The period's Poincaré map against the simulated period map.
  const ClosedLoop loop = relay_lag_msd(12.0);
  RunSettings run = settings(1.0, 1e-4);
  run.reference = 0.1;
  analysis::AnalysisOptions o;
  o.sampled = false;
  const analysis::Predictions p = analysis::analyse(loop, run, o);
  ASSERT_EQ(p.lprs.size(), 1u);
  ASSERT_TRUE(p.lprs[0].asymmetric.has_value());
  const analysis::AsymmetricRelayOscillation& a = *p.lprs[0].asymmetric;
  const double d = p.linear.command_bias;
  EXPECT_NEAR(d, 10.0, 1e-6);
  const SimulatedRelay sim(p.linear.to_sigma, 12.0, p.linear.delay_s, 10000.0,
                           std::min(a.high_s, a.low_s));
  const std::vector<double> fd = simulated_moduli(
      "asymmetric relay", [&](const VectorXd& x) { return sim.period(x, 12.0 - d, -12.0 - d); },
      a.section_state);
  const std::vector<double> exact = moduli(a.jacobian);
  fmt::print(
      "asymmetric relay at {:.6g} Hz ({:.6g} s and {:.6g} s): rho {:.9f} (Poincare map) {:.9f} "
      "(finite differences), rate {:+.5g} 1/s\n",
      a.frequency_hz, a.high_s, a.low_s, a.spectral_radius, fd.front(), a.growth_rate_per_s);
  for (std::size_t i = 0; i < fd.size(); ++i) EXPECT_NEAR(exact[i], fd[i], 1e-6) << i;
  EXPECT_NEAR(a.spectral_radius, fd.front(), 1e-6);
  EXPECT_TRUE(a.orbitally_stable);
  EXPECT_DOUBLE_EQ(a.growth_rate_per_s, std::log(a.spectral_radius) / (a.high_s + a.low_s));
}

}  // namespace
}  // namespace vsclab
