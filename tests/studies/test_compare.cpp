// The comparison study: its gains are the ones its tuning sweeps select, and its findings hold —
// the 2-VSC within its Test 2 band on the wire actuator, the first-order SMC's band first order
// in h with an ideal actuator and destroyed by the wire actuator, the HGO-VSC needing small ε and
// h.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

struct Ran {
  PreparedStudy study;
  StudyOutcome outcome;
  const RunConfig& run(const std::string& name) const {
    for (const auto& r : study.study.runs)
      if (r.name == name) return r;
    throw std::runtime_error("no run " + name);
  }
  const Metrics& m(const std::string& name) const { return result(name).metrics; }
  const RunResult& result(const std::string& name) const {
    for (const auto& r : outcome.runs)
      if (r.name == name) return r.result;
    throw std::runtime_error("no run " + name);
  }
};

Ran run_file(const std::string& file) {
  const fs::path out =
      fs::temp_directory_path() / ("vsclab_test_" + file + "_" + std::to_string(::getpid()));
  Ran r{load_study(fs::path(VSCLAB_SOURCE_DIR) / "studies" / file, builtin_catalog()), {}};
  r.outcome = run_study(r.study, out, {.plots = false, .quiet = true});
  fs::remove_all(out);
  return r;
}

TEST(CompareStudy, GainsAreTheOnesTheTuningSweepsSelect) {
  const Ran tuning = run_file("compare_tuning.toml");
  const PreparedStudy compare =
      load_study(fs::path(VSCLAB_SOURCE_DIR) / "studies" / "compare.toml", builtin_catalog());
  ASSERT_EQ(tuning.study.study.sweeps.size(), 10u);
  for (const auto& sc : tuning.study.study.sweeps) {
    SCOPED_TRACE(sc.name);
    EXPECT_EQ(sc.runs.size(), 25u);  // the same budget for every controller
    const std::string best = best_case(tuning.study, tuning.outcome, sc);
    ASSERT_FALSE(best.empty());
    std::size_t c = 0;
    while (tuning.study.study.runs[sc.runs[c]].name != best) ++c;
    const std::string target = sc.name.substr(std::string("tune_").size());  // e.g. "pi_t2"
    const RunConfig* chosen = nullptr;
    for (const auto& r : compare.study.runs)
      if (r.name == target) chosen = &r;
    ASSERT_NE(chosen, nullptr) << "compare.toml has no run " << target;
    for (std::size_t k = 0; k < sc.keys.size(); ++k) {
      const std::string param = sc.keys[k].substr(std::string("controller.").size());
      const double selected = std::stod(sc.values[c][k]);
      const double used = std::get<double>(chosen->controller.effective.at(param));
      EXPECT_DOUBLE_EQ(used, selected) << target << ": " << param << " should be the tuned value";
    }
  }
}

TEST(CompareStudy, Findings) {
  const Ran r = run_file("compare.toml");
  for (const auto& o : r.outcome.runs) {
    if (r.run(o.name).sweep.empty()) {
      EXPECT_TRUE(o.result.ok) << o.name << ": " << o.result.reason;
    }
  }

  // The 2-VSC on the wire actuator stays within its Test 2 band (1 N), with its tuned gains and the
  // paper's.
  EXPECT_LE(r.m("vsc2_t2").max_abs_error, 1.0);
  EXPECT_LE(r.m("vsc2_paper_t2").max_abs_error, 1.0);
  // ... and is the best controller on that chain.
  for (const char* other : {"smc1_t2", "hgo_vsc_t2", "super_twisting_t2", "pi_t2", "passive_t2"})
    EXPECT_LT(r.m("vsc2_t2").max_abs_error, r.m(other).max_abs_error) << other;
  for (const char* run : {"vsc2_t1", "vsc2_t2", "smc1_t1", "super_twisting_t2", "pi_t2"})
    EXPECT_EQ(r.m(run).value("contact_loss_fraction"), 0.0) << run;

  // First-order SMC (sgn) with the ideal actuator: band ∝ h.
  for (int i = 0; i < 4; ++i) {
    const double ratio = r.m("smc1_h_t1_00" + std::to_string(i)).max_abs_error /
                         r.m("smc1_h_t1_00" + std::to_string(i + 1)).max_abs_error;
    EXPECT_GT(ratio, 1.7) << i;
    EXPECT_LT(ratio, 2.3) << i;
  }
  // ... and with the wire actuator: a limit cycle that a smaller step does not remove.
  for (int i = 0; i < 5; ++i)
    EXPECT_GT(r.m("smc1_h_t2_00" + std::to_string(i)).max_abs_error, 50.0) << i;
  EXPECT_GT(r.m("smc1_h_t2_004").max_abs_error,
            0.7 * r.m("smc1_h_t2_000").max_abs_error);  // 16x smaller h
  EXPECT_GT(r.m("smc1_h_t2_004").max_abs_error, 20.0 * r.m("smc1_h_t1_004").max_abs_error);

  // HGO-VSC: with h = 1e-4 an observer fast enough to help is numerically unstable; small ε
  // works only with a small step.
  EXPECT_FALSE(r.result("hgo_eps_h_009").ok);  // ε = 3e-5, h = 1e-4
  EXPECT_FALSE(r.result("hgo_eps_h_012").ok);  // ε = 1e-5, h = 1e-4
  EXPECT_TRUE(r.result("hgo_eps_h_014").ok);   // ε = 1e-5, h = 1e-6
  EXPECT_LT(r.m("hgo_eps_h_014").max_abs_error,
            0.7 * r.m("hgo_eps_h_000").max_abs_error);  // vs ε = 1e-3, h = 1e-4
  // On the full run at h = 1e-4 it does not beat the passive pantograph by much.
  EXPECT_GT(r.m("hgo_vsc_t2").max_abs_error, 0.5 * r.m("passive_t2").max_abs_error);
}

}  // namespace
}  // namespace vsclab
