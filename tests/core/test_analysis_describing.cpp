// The describing functions that the laws declare (describing_function.h), each against the
// first Fourier coefficient of the law itself driven by σ = a sin ωt
// (analysis/numerical_describing_function.h). Suites are named analysis* (`ctest -R analysis`).

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>

#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/pi.h"
#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/analysis/numerical_describing_function.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"

namespace example {
void register_twisting(vsclab::Catalog& catalog);  // examples/custom_controller/twisting.cpp
}

namespace vsclab {
namespace {

using analysis::numerical_describing_function;
using cd = std::complex<double>;

/// |declared − numerical| / |numerical| at (a, ω).
double relative_error(const Controller& law, double a, double w) {
  const cd declared = law.describing_function()->N(a, w);
  const cd measured = numerical_describing_function(law, a, w);
  return std::abs(declared - measured) / std::abs(measured);
}

TEST(analysisDescribing, RelayIsFourKOverPiA) {
  const FirstOrderSmc smc({.K = 3.0, .phi = 0.0, .u0 = 7.0});
  const auto df = smc.describing_function();
  ASSERT_TRUE(df);
  EXPECT_EQ(df->offset, 7.0);
  EXPECT_EQ(df->relay_level, 3.0);
  EXPECT_NEAR(df->N(0.5, 10.0).real(), 4.0 * 3.0 / (std::numbers::pi * 0.5), 1e-12);
  EXPECT_EQ(df->N(0.5, 10.0).imag(), 0.0);
  for (const double a : {1e-3, 0.5, 40.0})
    for (const double w : {0.1, 10.0, 3000.0}) EXPECT_LT(relative_error(smc, a, w), 1e-3);
}

TEST(analysisDescribing, SaturationInsideAndBeyondTheLayer) {
  const FirstOrderSmc smc({.K = 2.0, .phi = 0.1, .u0 = 0.0});
  const auto df = smc.describing_function();
  ASSERT_TRUE(df);
  EXPECT_EQ(df->relay_level, 0.0);                  // not a relay: no LPRS
  EXPECT_DOUBLE_EQ(df->N(0.05, 1.0).real(), 20.0);  // K/φ inside the layer
  // Far beyond the layer it tends to the relay's 4K/(πa).
  EXPECT_NEAR(df->N(1e4, 1.0).real() / (8.0 / (std::numbers::pi * 1e4)), 1.0, 1e-4);
  for (const double a : {0.05, 0.1, 0.11, 0.3, 2.0}) EXPECT_LT(relative_error(smc, a, 5.0), 1e-3);
}

// Laws with memory: the sampled law acts up to one sample (2π/20000 of a period) late, an error
// of order 2π/20000 ≈ 3e-4 in N's phase; the tolerance is 2e-3.
constexpr double kMemoryTolerance = 2e-3;

TEST(analysisDescribing, SubOptimalLeadsByAsinBeta) {
  for (const double beta : {0.55, 0.7, 0.9, 0.99}) {
    const Suboptimal2Vsc law({.V = 5.0, .beta = beta});
    const cd n = law.describing_function()->N(0.2, 3.0);
    EXPECT_NEAR(std::arg(n), std::asin(beta), 1e-12);
    EXPECT_NEAR(std::abs(n), 4.0 * 5.0 / (std::numbers::pi * 0.2), 1e-12);
    for (const double a : {0.01, 0.2, 3.0})
      EXPECT_LT(relative_error(law, a, 3.0), kMemoryTolerance) << "beta " << beta << " a " << a;
  }
}

TEST(analysisDescribing, SuperTwistingDependsOnAmplitudeAndFrequency) {
  const SuperTwisting law({.C = 2.0, .lambda = 0.0, .alpha = 0.0, .u0 = 0.0});
  const cd n = law.describing_function()->N(0.04, 20.0);
  // κ = 2Γ(5/4)/(√π Γ(7/4)) = 1.1128…; the integral term lags by 90°.
  EXPECT_NEAR(n.real(), 1.11284 * law.lambda() / std::sqrt(0.04), 1e-4);
  EXPECT_NEAR(n.imag(), -4.0 * law.alpha() / (std::numbers::pi * 0.04 * 20.0), 1e-12);
  for (const double a : {1e-3, 0.04, 1.0})
    for (const double w : {2.0, 20.0, 200.0})
      EXPECT_LT(relative_error(law, a, w), kMemoryTolerance) << "a " << a << " w " << w;
}

TEST(analysisDescribing, TwistingPlugInDeclaresItsOwn) {
  Catalog catalog;
  example::register_twisting(catalog);
  const auto law =
      catalog.controllers.create("twisting", {{"r1", ParamValue(10.0)}, {"r2", ParamValue(4.0)}});
  const auto df = law->describing_function();
  ASSERT_TRUE(df);
  EXPECT_NEAR(std::arg(df->N(1.0, 1.0)), std::atan(0.4), 1e-12);
  for (const double a : {0.01, 1.0})
    for (const double w : {1.0, 50.0}) EXPECT_LT(relative_error(*law, a, w), kMemoryTolerance);
}

TEST(analysisDescribing, LawsWithoutOneDeclareNone) {
  const Pi pi;
  EXPECT_FALSE(pi.describing_function());
  EXPECT_THROW(numerical_describing_function(pi, 1.0, 1.0), ConfigError);
  const FirstOrderSmc smc;
  EXPECT_THROW(numerical_describing_function(smc, 0.0, 1.0), ConfigError);
  EXPECT_THROW(numerical_describing_function(smc, 1.0, -1.0), ConfigError);
}

}  // namespace
}  // namespace vsclab
