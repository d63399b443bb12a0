// The general loop in study files: file paths; the new run keys in sweeps; the metrics a study
// may name; vector-measurement studies (double integrator, linear surface, smc1; the
// mass-spring-damper's velocity) that load and run; and the laws' neutral defaults.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "general_loop_test_support.h"
#include "loader_support.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/source.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab_test {
namespace {

namespace fs = std::filesystem;
using namespace vsclab;

/// A source with a file parameter, to see where the loader resolves paths (the source itself
/// reads nothing).
struct ProbeParams {
  std::string file = "x.csv";
  static const ParamSchema<ProbeParams>& schema() {
    static const auto s =
        ParamSchema<ProbeParams>("path_probe").path("file", &ProbeParams::file, "a file");
    return s;
  }
};
class PathProbe final : public Source {
 public:
  using Params = ProbeParams;
  static constexpr const char* kName = "path_probe";
  explicit PathProbe(const Params& = {}) : Source(kName, 2) {}

 private:
  SourceValue do_evaluate(double) const override { return {}; }
};

TEST(LoopPaths, AFileIsRelativeToTheStudyFileAndAnOverrideToTheWorkingDirectory) {
  Catalog catalog = make_builtin_catalog();
  add_component<PathProbe>(catalog.sources, "probe");
  const std::string text =
      "[study]\nname = \"p\"\n[defaults]\nt_end_s = 0.01\n"
      "plant = { type = \"mass_spring_damper\" }\ncontroller = { type = \"pi\" }\n"
      "[[run]]\nname = \"file\"\ndisturbance = { input = { type = \"path_probe\", file = "
      "\"data/../data/d.csv\" } }\n"
      "[[run]]\nname = \"absolute\"\ndisturbance = { input = { type = \"path_probe\", file = "
      "\"/tmp/d.csv\" } }\n"
      "[[run]]\nname = \"set\"\ndisturbance = { input = { type = \"path_probe\" } }\n"
      "[[sweep]]\nname = \"w\"\nbase = \"set\"\ngrid = { \"disturbance.input.file\" = [\"g.csv\"] "
      "}\n";
  const PreparedStudy ps =
      load_study_text(text, "studies/sub/p.toml", catalog, {"set.disturbance.input.file=cwd.csv"});
  const auto file = [&](std::size_t i) {
    return std::get<std::string>(
        ps.study.runs[i].input_disturbance.at(0).component.params.at("file"));
  };
  EXPECT_EQ(file(0), "studies/sub/data/d.csv");
  EXPECT_EQ(file(1), "/tmp/d.csv");
  EXPECT_EQ(file(2), "cwd.csv");            // from --set: the working directory
  EXPECT_EQ(file(3), "studies/sub/g.csv");  // a sweep's value comes from the file
  EXPECT_EQ(ps.study.runs[3].name, "w_000");
}

TEST(LoopPaths, ATableSourceReadsItsFileNextToTheStudyWhereverVsclabRuns) {
  const fs::path d = loop_scratch("table");
  fs::create_directories(d / "sub" / "data");
  std::ofstream(d / "sub" / "data" / "profile.csv") << "t,value\n0.0,0.0\n0.01,1.0\n";
  const std::string text =
      "[study]\nname = \"t\"\n[[run]]\nname = \"r\"\nt_end_s = 0.02\nstep_s = 1e-3\n"
      "plant = { type = \"mass_spring_damper\" }\ncontroller = { type = \"pi\" }\n"
      "reference = { type = \"table\", file = \"data/profile.csv\" }\n";
  std::ofstream(d / "sub" / "t.toml") << text;
  // The study is given by a path from elsewhere (the test's working directory).
  const PreparedStudy ps = load_study(d / "sub" / "t.toml", builtin_catalog());
  const std::string file =
      std::get<std::string>(ps.study.runs[0].reference.at(0).component.params.at("file"));
  EXPECT_EQ(file, (d / "sub" / "data" / "profile.csv").lexically_normal().generic_string());
  ASSERT_TRUE(run_study(ps, d / "out", quiet_options()).all_ok());
  const auto r = csv_column(d / "out" / "r.csv", "reference_0");  // the position's
  ASSERT_EQ(r.size(), 21u);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_NEAR(r[5], 0.5, 1e-12);  // piecewise linear between the file's points
  EXPECT_EQ(r[10], 1.0);
  EXPECT_EQ(r[20], 1.0);  // the last value held
  fs::remove_all(d);
}

TEST(LoopRunKeys, SweepsDrawAndGridTheNewKeys) {
  const std::string text = di_study(
      "t_end_s = 0.01\ndisturbance = { input = { type = \"constant\", value = 0.5 } }\n"
      "reference = { type = \"constant\", value = 1.0 }\n"
      "[[sweep]]\nname = \"w\"\nbase = \"r\"\ndraws = 4\n"
      "grid = { \"reference.value\" = [1.0, 2.0], \"controller.surface.c\" = [1.0] }\n"
      "random = { \"disturbance.input.value\" = { uniform_rel = 0.2 } }\n");
  const std::string list_error = error_of(text);
  EXPECT_NE(list_error.find("c = 1"), std::string::npos)
      << list_error;  // a grid value is one number
  std::string fixed = text;
  fixed.replace(fixed.find(", \"controller.surface.c\" = [1.0]"),
                std::string(", \"controller.surface.c\" = [1.0]").size(), "");
  const PreparedStudy ps = load(fixed);
  const SweepConfig& sc = ps.study.sweeps.at(0);
  ASSERT_EQ(sc.runs.size(), 8u);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const RunConfig& rc = ps.study.runs[sc.runs[c]];
    EXPECT_EQ(param(rc.reference.at(0).component, "value"), c < 4 ? 1.0 : 2.0);
    const double d = param(rc.input_disturbance.at(0).component, "value");
    EXPECT_GE(d, 0.4);
    EXPECT_LE(d, 0.6);
  }
  // A *_rel draw needs a single source there.
  std::string none = fixed;
  none.replace(
      none.find("disturbance = { input = { type = \"constant\", value = 0.5 } }\n"),
      std::string("disturbance = { input = { type = \"constant\", value = 0.5 } }\n").size(), "");
  EXPECT_NE(error_of(none).find("random.\"disturbance.input.value\" = { uniform_rel } needs a "
                                "real parameter of the base run \"r\"; the run has no such key"),
            std::string::npos)
      << error_of(none);
}

TEST(LoopMetrics, AStudyNamesTheGenericMetricsAndThoseOfItsPlants) {
  // The double integrator declares no metric: a pantograph metric is refused, listing both kinds.
  const std::string text = di_study("[report]\nmetrics = [\"max_abs_sigma\", \"mean_force\"]\n");
  const std::string e = error_of(text);
  EXPECT_EQ(e.rfind(at(text, "[\"max_abs_sigma\"") +
                        ": [report]: metrics = \"mean_force\" is not a metric of this study's "
                        "runs; generic metrics: max_abs_error, t_max_abs_error_s, rms_error, "
                        "mean_output,",
                    0),
            0u)
      << e;
  EXPECT_EQ(e.find("metrics of the plant"), std::string::npos) << e;
  // With a pantograph run, its metrics are known and listed by plant.
  const std::string mixed = di_study(
      "[[run]]\nname = \"p\"\nplant = { type = \"pantograph\" }\ncontroller = { type = "
      "\"pi\", surface = {} }\n"
      "[report]\nmetrics = [\"mean_force\", \"min_forse\"]\n");
  const std::string m = error_of(mixed);
  EXPECT_NE(m.find("metrics = \"min_forse\" is not a metric of this study's runs (did you mean "
                   "\"min_force\"?)"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("; metrics of the plant pantograph: mean_force, std_force, min_force, "
                   "max_force, stat_min_force, stat_max_force, contact_loss_fraction, "
                   "contact_loss_events"),
            std::string::npos)
      << m;
}

TEST(LoopStudy, AVectorMeasurementStudyLoadsAndRuns) {
  // smc1 with K = 5 on σ = 1.5 x1 + x2 with d = 0.3: σ' = 1.5 x2 + u + d, and |1.5 x2 + d| ≤ 3.3
  // from x0 = (1, −2) on, so σ reaches 0 within |σ0| / (5 − 3.3) = 0.29 s and then stays in the
  // band a sampled sign law leaves, |σ| ≤ (K + |1.5 x2 + d|) h.
  const std::string text = di_study(
      "t_end_s = 4.0\nt_eval_start_s = 2.0\ndisturbance = { input = 0.3 }\n"
      "[report]\nmetrics = [\"max_abs_sigma\", \"max_abs_error\", \"reaching_time_s\"]\n");
  const PreparedStudy ps = load(text);
  const fs::path d = loop_scratch("di");
  const StudyOutcome o = run_study(ps, d, quiet_options());
  ASSERT_TRUE(o.all_ok());
  const Metrics& m = o.runs[0].result.metrics;
  // On σ = 0, x1 decays as e^{−1.5 t}: from |x1| < 1 at reaching (t < 0.3 s), |x1| < e^{−1.5·1.7}
  // at t ≥ 2 s, and x2 = −1.5 x1.
  const double h = 1e-3, x1_window = std::exp(-1.5 * 1.7);
  EXPECT_LT(m.max_abs_sigma, (5.0 + 1.5 * 1.5 * x1_window + 0.3) * h);
  EXPECT_GT(m.max_abs_sigma, 0.0);
  EXPECT_LT(m.max_abs_error, x1_window);
  const auto csv = csv_column(d / "r.csv", "sigma");
  EXPECT_EQ(csv.front(), -0.5);  // σ0 = 1.5·1 − 2
  const auto j = nlohmann::json::parse(std::ifstream(d / "summary.json"));
  EXPECT_EQ(j["runs"][0]["components"]["surface"]["type"], "linear");
  EXPECT_TRUE(j["metric_units"].contains("max_abs_sigma"));
  EXPECT_FALSE(j["metric_units"].contains("mean_force"));  // no pantograph here
  EXPECT_EQ(j["metric_better"]["max_abs_sigma"], "lower");
  fs::remove_all(d);
}

TEST(LoopStudy, TheMassSpringDamperMeasuresItsVelocity) {
  // y = (x, ẋ): the CSV's y_1 is the velocity state, and σ = 10 (x − r) + (ẋ − 0) of a linear
  // surface reads it (issue #23: it measured the position only).
  const std::string text =
      "[study]\nname = \"msd\"\n[[run]]\nname = \"r\"\nt_end_s = 0.05\nstep_s = 1e-4\n"
      "reference = 0.01\nrecord_states = true\n"
      "plant = { type = \"mass_spring_damper\", v0_m_s = 0.2 }\n"
      "controller = { type = \"smc1\", K = 5.0, u0 = 0.0, surface = { type = \"linear\", "
      "c = [10.0, 1.0] } }\n";
  const PreparedStudy ps = load(text);
  const fs::path d = loop_scratch("msd_velocity");
  ASSERT_TRUE(run_study(ps, d, quiet_options()).all_ok());
  const auto x = csv_column(d / "r.csv", "y_0"), v = csv_column(d / "r.csv", "y_1");
  const auto sx = csv_column(d / "r.csv", "plant.x"), sv = csv_column(d / "r.csv", "plant.v");
  const auto sigma = csv_column(d / "r.csv", "sigma");
  ASSERT_EQ(v.size(), sv.size());
  ASSERT_GT(v.size(), 100u);
  EXPECT_EQ(v.front(), 0.2);
  for (std::size_t i = 0; i < v.size(); ++i) {
    EXPECT_EQ(x[i], sx[i]) << i;
    EXPECT_EQ(v[i], sv[i]) << i;
  }
  EXPECT_NEAR(sigma.front(), 10.0 * (0.0 - 0.01) + 0.2, 1e-15);
  EXPECT_EQ(csv_column(d / "r.csv", "reference_1").front(), 0.0);
  fs::remove_all(d);
}

/// The default of the parameter `key` of `entry` (a registry entry).
template <class Entry>
ParamValue default_of(const Entry& entry, const std::string& key) {
  for (const ParamSpec& s : entry.params)
    if (s.name == key) return s.default_value;
  ADD_FAILURE() << entry.name << " has no parameter " << key;
  return ParamValue(0.0);
}

TEST(LoopDefaults, GenericLawsAndBlocksHaveNeutralDefaults) {
  // No offset, unit gains; the pantograph's values (u0 = -40 N, K = 200 N, C = 1e5,
  // g = 5000/7.6, V = 3000 N/s, rho = 3, the wire actuator) are stated by its studies.
  const Catalog& c = builtin_catalog();
  const std::vector<std::tuple<std::string, std::string, ParamValue>> defaults = {
      {"smc1", "K", 1.0},
      {"smc1", "u0", 0.0},
      {"smc1_implicit", "K", 1.0},
      {"smc1_implicit", "g", 1.0},
      {"smc1_implicit", "u0", 0.0},
      {"super_twisting", "C", 1.0},
      {"super_twisting", "u0", 0.0},
      {"super_twisting_implicit", "C", 1.0},
      {"super_twisting_implicit", "g", 1.0},
      {"super_twisting_implicit", "u0", 0.0},
      {"hgo_vsc", "order", std::int64_t{2}},
      {"hgo_vsc", "sliding_poles", std::vector<double>{-1.0}},
      {"hgo_vsc", "K", 1.0},
      {"hgo_vsc", "u0", 0.0},
      {"vsc2", "V", 1.0},
      {"pi", "u0", 0.0},
      {"passive", "u0", 0.0}};
  for (const auto& [law, key, value] : defaults)
    EXPECT_EQ(to_string(default_of(c.controllers.at(law), key)), to_string(value))
        << law << "." << key;
  EXPECT_EQ(to_string(default_of(c.actuators.at("second_order"), "omega_n_rad_s")), "1");
}

TEST(LoopDefaults, ALawWithItsDefaultsRegulatesAMassSpringDamper) {
  // The new user's case: the mass-spring-damper (m = 1 kg, c = 2 N s/m, k = 100 N/m) regulated
  // to r = 5 mm by smc1 with every law parameter left out: u = -1 N sgn(e). The relay exceeds
  // the k r = 0.5 N the spring needs, so x settles on r in a sampled limit cycle of 0.06 mm
  // (measured: max |e| = 6.18e-5 m over the window). With the pantograph's defaults (u0 = -40 N,
  // K = 200 N) the same run ends with max |e| = 9.97 mm, twice the reference, and "ok".
  const std::string text =
      "[study]\nname = \"msd\"\n[[run]]\nname = \"r\"\nt_end_s = 10.0\nstep_s = 1e-4\n"
      "t_eval_start_s = 8.0\nreference = 0.005\nplant = { type = \"mass_spring_damper\" }\n"
      "controller = { type = \"smc1\" }\n";
  const PreparedStudy ps = load(text);
  const fs::path d = loop_scratch("msd_defaults");
  const StudyOutcome o = run_study(ps, d, quiet_options());
  ASSERT_TRUE(o.all_ok());
  EXPECT_LT(o.runs[0].result.metrics.max_abs_error, 1e-4);  // 2 % of r
  fs::remove_all(d);
}

}  // namespace
}  // namespace vsclab_test
