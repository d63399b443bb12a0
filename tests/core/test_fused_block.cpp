// The fused evaluation hook (block.h, fused_block.h): for every block of the built-in catalog,
// with its defaults, evaluate() gives the same bits as output() and derivatives() called
// separately, with both outputs requested or one at a time; a block that overrides only
// do_output and do_derivatives (as a plug-in may) gets the default fused hook, which calls them;
// and the simple built-in blocks give the values of their equations worked out by hand.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/filters/transfer_function.h"
#include "vsclab/plants/double_integrator.h"
#include "vsclab/plants/mass_spring_damper.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

std::vector<double> pseudo_random(std::size_t n, std::uint64_t seed) {
  std::vector<double> v(n);
  for (auto& x : v) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    x = static_cast<double>(seed >> 11) * 0x1.0p-53 - 0.5;
  }
  return v;
}

/// evaluate() of `b` against output() and derivatives(), at a few (t, x, u).
void expect_same_as_separate_calls(const ContinuousBlock& b, const std::string& what) {
  const auto ns = static_cast<std::size_t>(b.num_states());
  const auto ni = static_cast<std::size_t>(b.num_inputs());
  const auto no = static_cast<std::size_t>(b.num_outputs());
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double t = 0.37 * static_cast<double>(seed);
    std::vector<double> x = pseudo_random(ns, seed), u = pseudo_random(ni, seed + 100);
    b.initial_state(x);  // a meaningful state (the pantograph's equilibrium), then disturbed
    const std::vector<double> kick = pseudo_random(ns, seed + 7);
    for (std::size_t i = 0; i < ns; ++i) x[i] += 1e-3 * kick[i];
    std::vector<double> y1(no), y2(no, -7.0), dx1(ns), dx2(ns, -7.0);
    b.output(t, x, u, y1);
    b.derivatives(t, x, u, dx1);
    b.evaluate(t, x.data(), u.data(), y2.data(), dx2.data());
    EXPECT_EQ(y1, y2) << what;
    EXPECT_EQ(dx1, dx2) << what;
    std::vector<double> y3(no, -7.0), dx3(ns, -7.0);
    b.evaluate(t, x.data(), u.data(), y3.data(), nullptr);   // output only
    b.evaluate(t, x.data(), u.data(), nullptr, dx3.data());  // derivatives only
    EXPECT_EQ(y1, y3) << what;
    EXPECT_EQ(dx1, dx3) << what;
  }
}

TEST(coreFusedBlock, BuiltinBlocksGiveTheSeparateCallsBits) {
  const Catalog cat = make_builtin_catalog();
  for (const auto& [name, e] : cat.plants.entries())
    expect_same_as_separate_calls(*cat.plants.create(name), "plant " + name);
  for (const auto& [name, e] : cat.actuators.entries())
    expect_same_as_separate_calls(*cat.actuators.create(name), "actuator " + name);
  for (const auto& [name, e] : cat.filters.entries())
    expect_same_as_separate_calls(*cat.filters.create(name), "filter " + name);
}

/// evaluate(), output() and derivatives() of `b` at (t, x, u), each against y and ẋ worked out
/// by hand from the block's equations.
void expect_hand_values(const ContinuousBlock& b, std::vector<double> x, std::vector<double> u,
                        const std::vector<double>& y_hand, const std::vector<double>& dx_hand,
                        const std::string& what) {
  const double t = 0.3;
  std::vector<double> y(y_hand.size(), -7.0), dx(dx_hand.size(), -7.0);
  auto expect_near = [&](const std::vector<double>& got, const std::vector<double>& hand,
                         const char* call) {
    ASSERT_EQ(got.size(), hand.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      EXPECT_NEAR(got[i], hand[i], 1e-12 * (1.0 + std::abs(hand[i])))
          << what << " " << call << " [" << i << "]";
  };
  b.evaluate(t, x.data(), u.data(), y.data(), dx.data());
  expect_near(y, y_hand, "evaluate y");
  expect_near(dx, dx_hand, "evaluate dx");
  std::fill(y.begin(), y.end(), -7.0);
  std::fill(dx.begin(), dx.end(), -7.0);
  b.output(t, x, u, y);
  b.derivatives(t, x, u, dx);
  expect_near(y, y_hand, "output");
  expect_near(dx, dx_hand, "derivatives");
}

TEST(coreFusedBlock, BuiltinBlocksGiveTheirEquationsByHand) {
  // Mass–spring–damper, m ẍ + c ẋ + k x = u + d, with m = 2, c = 3, k = 5, d = 0.5 at
  // x = 0.2, ẋ = −0.4, u = 1.5:  ẍ = (1.5 + 0.5 − 3·(−0.4) − 5·0.2)/2 = (2 + 1.2 − 1)/2 = 1.1;
  // y = (x, ẋ).
  expect_hand_values(MassSpringDamper({.mass_kg = 2.0,
                                       .damping_N_s_per_m = 3.0,
                                       .stiffness_N_per_m = 5.0,
                                       .disturbance_N = 0.5}),
                     {0.2, -0.4}, {1.5}, {0.2, -0.4}, {-0.4, 1.1}, "mass_spring_damper");
  // Double integrator, ẋ1 = x2, ẋ2 = b u, y = (x1, x2), with b = 4 at x = (0.3, −0.7),
  // u = 0.25:  ẋ = (−0.7, 4·0.25) = (−0.7, 1).
  expect_hand_values(DoubleIntegrator({.gain = 4.0}), {0.3, -0.7}, {0.25}, {0.3, -0.7}, {-0.7, 1.0},
                     "double_integrator");
  // Second-order actuator, f̈ = ω_n² (K u − f) − 2ζω_n ḟ, with ω_n = 10, ζ = 0.5, K = 2 at
  // f = 0.1, ḟ = 0.4, u = 0.3:  f̈ = 100·(0.6 − 0.1) − 2·0.5·10·0.4 = 50 − 4 = 46.
  expect_hand_values(SecondOrderActuator({.omega_n_rad_s = 10.0, .zeta = 0.5, .gain = 2.0}),
                     {0.1, 0.4}, {0.3}, {0.1}, {0.4, 46.0}, "second_order");
  // First-order lag, ẋ = (K u − x)/τ, y = x, with τ = 0.5, K = 3 at x = 0.2, u = 0.4:
  // ẋ = (1.2 − 0.2)/0.5 = 2.
  expect_hand_values(FirstOrderLag({.tau_s = 0.5, .gain = 3.0}), {0.2}, {0.4}, {0.2}, {2.0},
                     "first_order_lag");
  // Integrator, ẋ = K u, y = x, with K = 3 at x = 0.2, u = 0.4:  ẋ = 1.2.
  expect_hand_values(Integrator({.gain = 3.0}), {0.2}, {0.4}, {0.2}, {1.2}, "integrator");
  // Ideal gain, y = K u, no state, with K = 2.5 at u = 0.4:  y = 1.
  expect_hand_values(IdealGain({.gain = 2.5}), {}, {0.4}, {1.0}, {}, "ideal_gain");
  // Transfer function (s + 3)/(s² + 3s + 2) in controllable canonical form, x0 = U/(s² + 3s + 2)
  // and x1 = ẋ0: y = 3 x0 + x1, ẋ1 = u − 2 x0 − 3 x1. At x = (0.5, −0.2), u = 1:
  // y = 1.5 − 0.2 = 1.3, ẋ = (−0.2, 1 − 1 + 0.6) = (−0.2, 0.6).
  expect_hand_values(TransferFunction({.numerator = {1.0, 3.0}, .denominator = {1.0, 3.0, 2.0}}),
                     {0.5, -0.2}, {1.0}, {1.3}, {-0.2, 0.6}, "transfer_function");
  // Biproper and not monic: (4s + 2)/(2s + 8) = 2 − 7/(s + 4): y = 2u − 7x, ẋ = u − 4x. At
  // x = 0.1, u = 0.5: y = 1 − 0.7 = 0.3, ẋ = 0.5 − 0.4 = 0.1.
  expect_hand_values(TransferFunction({.numerator = {4.0, 2.0}, .denominator = {2.0, 8.0}}), {0.1},
                     {0.5}, {0.3}, {0.1}, "transfer_function biproper");
}

// make_coefficients<N>(at<I>(v)...) (coefficients.h): every index once, or no compilation.
static_assert(detail::is_permutation_of_indices<3, 2, 0, 1>());
static_assert(!detail::is_permutation_of_indices<3, 0, 1>());     // one missing
static_assert(!detail::is_permutation_of_indices<3, 0, 1, 1>());  // one twice
static_assert(!detail::is_permutation_of_indices<2, 0, 2>());     // out of range

TEST(coreFusedBlock, CoefficientsAreFilledByIndex) {
  enum : std::size_t { kA, kB, kC, kN };
  const auto c = make_coefficients<kN>(at<kC>(3.0), at<kA>(1.0), at<kB>(2.0));
  EXPECT_EQ(c, (std::array<double, kN>{1.0, 2.0, 3.0}));
  // A block's array is its parameters by name: the mass-spring-damper's, set by hand.
  MassSpringDamperParams p;
  p.mass_kg = 2.5, p.damping_N_s_per_m = 0.5, p.stiffness_N_per_m = 40.0, p.disturbance_N = -1.0;
  const MassSpringDamper block(p);
  const auto& m = block.coefficients();
  EXPECT_EQ(m[MassSpringDamper::kMass], 2.5);
  EXPECT_EQ(m[MassSpringDamper::kDamping], 0.5);
  EXPECT_EQ(m[MassSpringDamper::kStiffness], 40.0);
  EXPECT_EQ(m[MassSpringDamper::kDisturbance], -1.0);
}

TEST(coreFusedBlock, TwoHookBlockGetsTheDefaultFusedHook) {
  struct TwoHooks final : Filter {
    TwoHooks() : Filter("two_hooks", 1, 1, 1, false) {}
    mutable int outputs = 0, derivatives = 0;  // call counts, for this test only
    void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
      ++derivatives;
      dx[0] = u[0] - x[0];
    }
    void do_output(double, ConstSpan x, ConstSpan, Span y) const override {
      ++outputs;
      y[0] = 2.0 * x[0];
    }
  };
  const TwoHooks b;
  const double x = 0.25, u = 1.0;
  double y = 0.0, dx = 0.0;
  b.evaluate(0.0, &x, &u, &y, &dx);
  EXPECT_EQ(y, 0.5);
  EXPECT_EQ(dx, 0.75);
  EXPECT_EQ(b.outputs, 1);
  EXPECT_EQ(b.derivatives, 1);
  b.evaluate(0.0, &x, &u, &y, nullptr);
  EXPECT_EQ(b.outputs, 2);
  EXPECT_EQ(b.derivatives, 1);  // not asked for
  expect_same_as_separate_calls(b, "two-hook filter");
}

}  // namespace
}  // namespace vsclab
