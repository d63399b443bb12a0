#pragma once
/// \file analyze_test_support.h
/// Helpers of the `vsclab analyze` tests (test_analyze.cpp, test_analyze_orbits.cpp): the relay
/// study, the fixture that writes a study and analyses it in a scratch folder, and the relative
/// difference.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.h"

namespace vsclab_test {

/// A relay → lag 0.1 s → m ẍ + 2 ẋ + 100 x = u (σ = x) study: the loop of
/// analysisPredictions.RelayThroughALagAndAResonance, and a PI run without a describing
/// function. `extra` is appended.
inline constexpr const char* kStudy = R"([study]
name = "relay_lag"

[defaults]
t_end_s = 20.0
step_s = 1e-4
t_eval_start_s = 10.0
plant = { type = "mass_spring_damper", x0_m = 0.01 }
filters = [{ type = "first_order_lag", tau_s = 0.1 }]

[[run]]
name = "relay"
controller = { type = "smc1", K = 1.0, phi = 0.0, u0 = 0.0 }

[[run]]
name = "pi"
controller = { type = "pi" }
)";

class Analyze : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch("analyze", ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path study(const std::string& text) {
    const std::filesystem::path f = dir_ / "s.toml";
    std::ofstream(f) << text;
    return f;
  }
  CliResult analyze(const std::filesystem::path& f) {
    return cli("analyze " + f.string() + " --out " + out().string() + " -q -j 2 --no-plots");
  }
  std::filesystem::path out() const { return dir_ / "out"; }
  /// Expects exit 2, `message` in the output and no output folder.
  void expect_refused(const std::filesystem::path& f, const std::string& message) {
    const auto r = analyze(f);
    EXPECT_EQ(r.code, 2) << slurp(f) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << slurp(f) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out())) << slurp(f);
  }
  std::filesystem::path dir_;
};

/// The relative difference of a from b.
inline double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace vsclab_test
