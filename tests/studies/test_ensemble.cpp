// Ensemble stepping (ensemble.h): W cases of one chain stepped in lockstep give, case by case,
// the bits of each case's own scalar run — every metric, the exceedance list and the error
// profile entry by entry (both switched on and non-empty) — on the robustness study's cases
// (random catenaries, speeds, Test 3's noise, its controllers), on compare.toml's HGO ε × h
// sweep (lanes that diverge among lanes that do not), on every built-in controller with every
// plant that has a lane path (ensemble_coverage.toml), with each of the three steppers, on laws
// with gain schedules sampled on the lanes (ensemble_schedules.toml), with quantized and exact
// sensors measured on the lanes (ensemble_sensors.toml), for AVX2 (4 lanes) and
// AVX-512 (8) where the CPU has them; and cases that cannot share a pass are refused.

#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "ensemble_check.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;
using test::archs;
using test::check;
using test::expect_same;
using test::runs_named;

/// The study `name` of studies/, with the exceedance list and the error profile switched on.
PreparedStudy load(const std::string& name, const std::string& exceed_band,
                   const std::string& profile_window_s) {
  return load_study(fs::path(VSCLAB_SOURCE_DIR) / "studies" / (name + ".toml"), builtin_catalog(),
                    {"all.exceed_band=" + exceed_band, "all.profile_window_s=" + profile_window_s});
}

TEST(Ensemble, RobustnessCasesGiveTheirScalarBits) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = load("robustness", "0.5", "0.5");
  // Every base of the sweep (one controller each): its first 8 cases, which differ in the
  // catenary's draw, the speed and the noise seed. Each group measures, samples and accumulates
  // on the lanes (check_on_lanes: the study's ensembles take the fast path).
  std::map<std::string, std::vector<std::size_t>> by_controller;
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i) {
    const RunConfig& r = ps.study.runs[i];
    auto& g = by_controller[r.controller.type];
    if (r.sweep == "robust" && g.size() < 8) g.push_back(i);
  }
  std::vector<std::vector<std::size_t>> groups;
  for (const auto& [type, g] : by_controller) groups.push_back(g);
  ASSERT_GE(groups.size(), 6u);
  for (const auto& g : groups) {
    ASSERT_EQ(g.size(), 8u);
    test::expect_on_lanes(ps, g, "robust " + ps.study.runs[g[0]].controller.type);
  }
}

/// The robustness study's first 8 cases of vsc2, lane j of each ensemble from studies[j % n]
/// (the same cases loaded with other settings), in lanes and alone: every lane its scalar bits,
/// the ensemble sampling on the lanes or not as `on_lanes` says, and `check(alone, j, what)` for
/// what each test asks of lane j's scalar run.
template <class Check>
void check_mixed_settings(const std::vector<PreparedStudy>& studies, bool on_lanes, Check check) {
  std::vector<std::size_t> idx;
  const std::vector<RunConfig>& runs = studies[0].study.runs;
  for (std::size_t i = 0; i < runs.size() && idx.size() < 8; ++i)
    if (runs[i].sweep == "robust" && runs[i].controller.type == "vsc2") idx.push_back(i);
  ASSERT_EQ(idx.size(), 8u);
  for (const LaneArch arch : archs()) {
    const auto w = static_cast<std::size_t>(lane_width(arch));
    std::vector<const Simulator*> group;
    for (std::size_t j = 0; j < w; ++j)
      group.push_back(&studies[j % studies.size()].simulators[idx[j]]);
    const auto e = Ensemble::make(group, arch);
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->samples_on_lanes(), on_lanes) << to_string(arch);
    const std::vector<RunResult> lanes = e->run();
    ASSERT_EQ(lanes.size(), w);
    for (std::size_t j = 0; j < w; ++j) {
      const std::string what = std::string(to_string(arch)) + " lane " + std::to_string(j);
      const RunResult alone = group[j]->run();
      check(alone, j, what);
      expect_same(*group[j], alone, lanes[j], what);
    }
  }
}

// Cases that share a pass but not their metric settings (here the profile windows, and the
// exceedance band, which alone would not keep them apart) share lanes too: each then keeps its
// own metrics, not the lanes' accumulator (BasicMetricsAccumulator<T> holds one window for all
// lanes), and its own measurement. Half the lanes from one setting, half from the other, and
// every lane gives its scalar bits.
TEST(Ensemble, CasesWithOtherMetricSettingsShareLanesWithTheirOwnMetrics) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  std::vector<PreparedStudy> studies;
  studies.push_back(load("robustness", "0.5", "0.5"));
  studies.push_back(load("robustness", "0.3", "0.25"));
  const RunSettings &s0 = studies[0].simulators[0].settings(),
                    &s1 = studies[1].simulators[0].settings();
  EXPECT_NE(s0.exceed_band, s1.exceed_band);
  EXPECT_NE(s0.profile_window_s, s1.profile_window_s);
  check_mixed_settings(studies, false,
                       [](const RunResult& alone, std::size_t, const std::string& what) {
                         EXPECT_FALSE(alone.metrics.exceedances.empty()) << what;
                         EXPECT_FALSE(alone.metrics.profile.empty()) << what;
                       });
}

// Cases whose metric settings differ only in the exceedance band accumulate their metrics, and
// measure, on the lanes: the accumulator holds each lane's band (BasicMetricsAccumulator<T>'s
// exceed_band), and a lane whose band is 0 analyses no exceedance, as its scalar run. Three
// bands in turn, 0 among them, and every lane gives its scalar bits.
TEST(Ensemble, CasesWithOtherExceedanceBandsAccumulateOnTheLanes) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  std::vector<PreparedStudy> studies;
  for (const char* band : {"0.5", "0.3", "0"}) studies.push_back(load("robustness", band, "0.5"));
  for (const PreparedStudy& ps : studies)  // the bands differ, the windows do not
    EXPECT_EQ(ps.simulators[0].settings().profile_window_s, 0.5);
  EXPECT_EQ(studies[2].simulators[0].settings().exceed_band, 0.0);
  check_mixed_settings(studies, true,
                       [](const RunResult& alone, std::size_t j, const std::string& what) {
                         EXPECT_EQ(alone.metrics.exceedances.empty(), j % 3 == 2) << what;
                       });
}

TEST(Ensemble, DivergingLanesFailAsTheirScalarRunsAndTheOthersGoOn) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = load("compare", "0.5", "0.5");
  // hgo_eps_h: ε × h (h the inner key); the five cases at h = 1e-4 share a pass, and the ones
  // with ε = 3e-5 and 1e-5 diverge there.
  const std::vector<std::size_t> all = runs_named(ps, "hgo_eps_h_");
  ASSERT_EQ(all.size(), 15u);
  std::vector<std::size_t> h_1e4;
  for (std::size_t i = 0; i < all.size(); i += 3) h_1e4.push_back(all[i]);
  int failed = 0;
  for (const std::size_t i : h_1e4) failed += ps.simulators[i].run().ok ? 0 : 1;
  EXPECT_EQ(failed, 2);  // the lanes below include diverging ones
  for (const LaneArch arch : archs())
    EXPECT_EQ(check(ps, h_1e4, arch), (5 + lane_width(arch) - 1) / lane_width(arch));
}

TEST(Ensemble, CasesThatCannotSharePassesAreRefused) {
  const PreparedStudy ps = load("compare", "0", "0");
  const std::vector<std::size_t> hgo = runs_named(ps, "hgo_eps_h_");
  ASSERT_GE(hgo.size(), 2u);
  const Simulator& a = ps.simulators[hgo[0]];
  const Simulator& b = ps.simulators[hgo[1]];  // another step
  EXPECT_NE(a.settings().step_s, b.settings().step_s);
  EXPECT_FALSE(Ensemble::compatible(a, b));
  const std::vector<const Simulator*> two{&a, &b};
  for (const LaneArch arch : archs()) EXPECT_EQ(Ensemble::make(two, arch), nullptr);
  const std::vector<const Simulator*> one{&a};
  EXPECT_EQ(Ensemble::make(one, LaneArch::Scalar), nullptr);
}

// A choice that the lanes cannot vary (the pantograph's contact model, Pantograph::
// lanes_compatible) keeps two cases apart in compatible(), so that the runner does not group
// them (a group that make() then refuses runs every one of its cases in the scalar path).
TEST(Ensemble, ContactModelKeepsCasesApart) {
  const fs::path file =
      fs::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" / "ensemble_coverage.toml";
  const PreparedStudy uni = load_study(file, builtin_catalog());
  const PreparedStudy bi =
      load_study(file, builtin_catalog(), {"panto_vsc2.plant.contact=bilateral"});
  std::size_t i = 0;
  while (i < uni.study.runs.size() && uni.study.runs[i].name != "panto_vsc2") ++i;
  ASSERT_LT(i, uni.study.runs.size());
  ASSERT_EQ(bi.study.runs[i].name, "panto_vsc2");
  const Simulator &a = uni.simulators[i], &b = bi.simulators[i];
  EXPECT_TRUE(Ensemble::compatible(a, a));
  EXPECT_TRUE(Ensemble::compatible(b, b));
  EXPECT_FALSE(Ensemble::compatible(a, b));
  EXPECT_FALSE(Ensemble::compatible(b, a));
  const std::vector<const Simulator*> two{&a, &b};
  for (const LaneArch arch : archs()) EXPECT_EQ(Ensemble::make(two, arch), nullptr);
}

// Every built-in controller (the implicit laws included) on every plant with a lane path (kLanes:
// the pantograph, the mass-spring-damper, the double integrator), exceedances and profiles on
// (tests/studies/data/ensemble_coverage.toml): each base's 8 cases, which differ in the plant's
// coefficients, the band and the noise seed, in lanes and alone.
void check_coverage(const std::vector<std::string>& overrides) {
  const PreparedStudy ps = load_study(
      fs::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" / "ensemble_coverage.toml",
      builtin_catalog(), overrides);
  const std::vector<std::string> lane_plants{"double_integrator", "mass_spring_damper",
                                             "pantograph"};
  // Every built-in plant has a lane path today. A new one fails here: add it to the study if it
  // has a lane path, or say here why it is left out.
  EXPECT_EQ(builtin_catalog().plants.names(), lane_plants);
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> by_pair;
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i) {
    const RunConfig& r = ps.study.runs[i];
    if (!r.sweep.empty()) by_pair[{r.plant.type, r.controller.type}].push_back(i);
  }
  // The study holds every pair, and only those: a controller added to the catalog fails here
  // until it is added to the study.
  const std::vector<std::string> controllers = builtin_catalog().controllers.names();
  ASSERT_EQ(controllers.size(), 8u);
  for (const std::string& plant : lane_plants)
    for (const std::string& controller : controllers)
      EXPECT_EQ(by_pair.count({plant, controller}), 1u) << plant << " with " << controller;
  EXPECT_EQ(by_pair.size(), lane_plants.size() * controllers.size());
  // The cases of a pair differ in their exceedance bands, which the lanes' accumulator holds per
  // lane, and every pair measures and accumulates on the lanes: the double integrator's laws on
  // sigma through their surfaces too (5 pairs: a linear surface on both channels, or the error
  // of channel 0), measured on both channels.
  std::size_t with_surface = 0;
  for (const auto& [pair, g] : by_pair) with_surface += !ps.study.runs[g[0]].surface.type.empty();
  EXPECT_EQ(with_surface, 5u);
  for (const auto& [pair, g] : by_pair) {
    ASSERT_EQ(g.size(), 8u) << pair.first << " with " << pair.second;
    test::expect_on_lanes(ps, g, pair.first + " with " + pair.second);
  }
}

TEST(Ensemble, EveryControllerOnEveryLanePlantGivesItsScalarBits) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  check_coverage({});  // the study's stepper, rk4
}

// The same cases with the other two steppers: each lane steps with odeint's euler and explicit
// midpoint over the lane arrays (odeint_steppers.h, lane_algebra.h) as its scalar run does.
TEST(Ensemble, EulerAndMidpointInLanesGiveTheirScalarBits) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  for (const char* stepper : {"euler", "midpoint"}) {
    SCOPED_TRACE(stepper);
    check_coverage({std::string("all.stepper=") + stepper});
  }
}

/// Every file of a folder (the journal aside: it holds wall times), by relative path.
std::map<std::string, std::string> folder(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(e.path(), dir).string();
    if (!e.is_regular_file() || name.rfind("journal", 0) == 0) continue;
    std::ifstream in(e.path(), std::ios::binary);
    out[name] = std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return out;
}

/// A small robustness-like study: three controllers on Test 2's chain, random catenaries and
/// noise seeds, and a grid whose inner key is the step (consecutive cases cannot share a pass).
const char* const kSweepStudy = R"(
[study]
name = "lanes"
seed = 7
[defaults]
t_end_s = 0.6
step_s = 1e-4
reference = 100.0
t_eval_start_s = 0.2
exceed_band = 2.0
profile_window_s = 0.1
plant = { type = "pantograph", t_ramp_s = 0.0, v_max_m_s = 55.0 }
saturation = { upper = 0.0 }
actuator = { type = "second_order" }
sensor = { noise = "uniform", amplitude = 2.0, noise_period_s = 1e-3, seed = 1 }
[[run]]
name = "vsc2"
filters = [{ type = "integrator" }, { type = "first_order_lag", tau_s = 0.1 }]
controller = { type = "vsc2", V = 1000.0, beta = 0.6 }
[[run]]
name = "smc1"
controller = { type = "smc1", K = 10.0, phi = 3.0, u0 = -40.0 }
[[run]]
name = "hgo_vsc"
controller = { type = "hgo_vsc", order = 3, sliding_poles = [-60.0, -60.0], epsilon_s = 3e-4, K = 2.0, u0 = -40.0 }
[[sweep]]
name = "robust"
bases = ["vsc2", "smc1", "hgo_vsc"]
draws = 3
signals = false
allow_failures = true
[sweep.grid]
"plant.v_max_m_s" = [40.0, 80.0]
step_s = [1e-4, 5e-5]
[sweep.random]
"plant.kc0_N_per_m" = { uniform_rel = 0.2 }
"plant.mc0_kg" = { uniform_rel = 0.2 }
"sensor.seed" = { integers = [1, 1000000] }
)";

TEST(Ensemble, SweepsGiveTheSameFilesWithAndWithoutLanes) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = load_study_text(kSweepStudy, "lanes.toml", builtin_catalog());
  const fs::path base =
      fs::temp_directory_path() / ("vsclab_ensemble_" + std::to_string(::getpid()));
  RunOptions opt{.plots = false, .quiet = true, .threads = 2};
  const StudyOutcome lanes = run_study(ps, base / "lanes", opt);
  opt.ensemble = false;
  const StudyOutcome scalar = run_study(ps, base / "scalar", opt);
  EXPECT_EQ(lanes.in_lanes, 36u);  // every sweep case: groups of one base and one step
  EXPECT_EQ(scalar.in_lanes, 0u);
  EXPECT_EQ(lanes.computed, scalar.computed);
  const auto a = folder(base / "lanes"), b = folder(base / "scalar");
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    const auto it = b.find(name);
    ASSERT_NE(it, b.end()) << name;
    EXPECT_TRUE(text == it->second) << name << " differs";
  }
  fs::remove_all(base);
}

/// Cases whose evaluation windows differ (t_eval_start_s), side by side in one ensemble, give
/// their scalar bits: nothing in the engine may assume the lanes share a window.
TEST(Ensemble, CasesWithDifferentWindowsInOneEnsembleGiveTheirScalarBits) {
  const std::vector<LaneArch> lane_archs = archs();
  if (lane_archs.empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  std::string text = kSweepStudy;
  const std::string from = "step_s = [1e-4, 5e-5]";
  text.replace(text.find(from), from.size(), "t_eval_start_s = [0.2, 0.35]");
  const PreparedStudy ps = load_study_text(text, "lanes.toml", builtin_catalog());
  // Eight cases of base vsc2 (the first 12 cases), the two windows alternating.
  std::vector<std::size_t> early, late, idx;
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i) {
    if (ps.study.runs[i].name.rfind("robust_", 0) != 0 || early.size() + late.size() == 12)
      continue;
    (ps.simulators[i].settings().t_eval_start_s == 0.2 ? early : late).push_back(i);
  }
  ASSERT_GE(early.size(), 4u);
  ASSERT_GE(late.size(), 4u);
  for (std::size_t j = 0; j < 4; ++j) idx.push_back(early[j]), idx.push_back(late[j]);
  for (const LaneArch arch : lane_archs) EXPECT_GT(check(ps, idx, arch), 0) << to_string(arch);
}

// Laws with scheduled parameters, on the train speed (through the pantograph's lane
// evaluation), the time and the reference (tests/studies/data/ensemble_schedules.toml): the
// schedules and the sample run on the lanes (samples_on_lanes), and every case gives its scalar
// bits. Lanes whose schedules differ in their number of knots still share an ensemble, with the
// sample per lane, and give their scalar bits too.
TEST(Ensemble, ScheduledLawsSampleOnTheLanesAndGiveTheirScalarBits) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const fs::path file =
      fs::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" / "ensemble_schedules.toml";
  const PreparedStudy ps = load_study(file, builtin_catalog());
  for (const std::string sweep : {"speed", "time", "reference"}) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, sweep);
    ASSERT_EQ(g.size(), 8u) << sweep;
    test::expect_on_lanes(ps, g, sweep);
  }
  const PreparedStudy four =
      load_study(file, builtin_catalog(),
                 {"speed_vsc2.controller.V.knots=[10.0, 30.0, 45.0, 60.0]",
                  "speed_vsc2.controller.V.values=[600.0, 1500.0, 1200.0, 900.0]"});
  const auto base = [](const PreparedStudy& p) {
    std::size_t i = 0;
    while (p.study.runs.at(i).name != "speed_vsc2") ++i;
    return &p.simulators[i];
  };
  const std::vector<const Simulator*> mixed{base(ps), base(four)};
  for (const LaneArch arch : archs()) {
    const auto e = Ensemble::make(mixed, arch);
    ASSERT_NE(e, nullptr) << to_string(arch);
    EXPECT_FALSE(e->samples_on_lanes()) << to_string(arch);
    const std::vector<RunResult> r = e->run();
    ASSERT_EQ(r.size(), 2u);
    for (std::size_t j = 0; j < 2; ++j)
      expect_same(*mixed[j], mixed[j]->run(), r[j], std::string(to_string(arch)) + " mixed");
  }
}

// The sensor's reading on the lanes (tests/studies/data/ensemble_sensors.toml): quantized sensors,
// each lane with its own step (0: none), exact sensors beside quantized ones, with and without
// noise: the measurement runs on the lanes (samples_on_lanes), and every case gives its scalar
// bits.
TEST(Ensemble, QuantizedSensorsMeasureOnTheLanesAndGiveTheirScalarBits) {
  if (archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = load_study(
      fs::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" / "ensemble_sensors.toml",
      builtin_catalog());
  for (const std::string sweep : {"exact", "noisy"}) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, sweep);
    ASSERT_EQ(g.size(), 8u) << sweep;
    std::size_t quantized = 0;
    for (const std::size_t i : g)
      quantized += ps.simulators[i].loop().sensor.params().quantization_step.at(0) > 0.0;
    EXPECT_GE(quantized, 4u) << sweep;  // quantized lanes, and (`exact`) unquantized beside them
    test::expect_on_lanes(ps, g, sweep);
  }
}

}  // namespace
}  // namespace vsclab
