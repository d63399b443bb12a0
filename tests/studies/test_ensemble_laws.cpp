// Ensembles that sample on the lanes (Ensemble::samples_on_lanes: the measurement, σ, the laws'
// lane sample and the metrics) and give every case the bits of its scalar run, for AVX2 and
// AVX-512 where the CPU has them: the implicit laws (tests/studies/data/ensemble_implicit.toml),
// references that vary (ensemble_references.toml), sensors slower than the step
// (ensemble_sensors.toml), transfer functions in the chain (ensemble_transfer_function.toml)
// surfaces on two measured channels (ensemble_surfaces.toml), and sources evaluated on the lanes
// (ensemble_sources.toml).

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "driven_plant.h"
#include "ensemble_check.h"
#include "vsclab/controllers/passive.h"
#include "vsclab/core/actuators/ideal_gain.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/sources/sine_source.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

TEST(Ensemble, ImplicitLawsSampleOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_implicit");
  for (const std::string law : {"smc1_implicit", "super_twisting_implicit"}) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, law);
    for (const std::size_t i : g) EXPECT_EQ(ps.simulators[i].loop().controller->type_name(), law);
    ASSERT_EQ(g.size(), 8u) << law;
    test::expect_on_lanes(ps, g, law);
  }
}

// References of every kind of source, a lane's own in each lane (one ensemble holds a sine, a
// step, a ramp and a square wave; another a table, a sum with a chirp, a constant source and a
// number); a law on the measurement against sines of their own; a schedule on the reference
// while the reference moves. Each lane's case gives its references at t (LaneCase::references).
TEST(Ensemble, VaryingReferencesMeasureOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_references");
  std::set<std::string> kinds;
  for (const std::size_t i : test::sweep_runs(ps, "kinds")) {
    const auto& refs = ps.simulators[i].loop().reference;
    kinds.insert(refs.empty() ? "number" : refs[0]->type_name());
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"constant", "number", "ramp", "sine", "square", "step",
                                          "sum", "table"}));
  // `kinds` mixes types in every ensemble: each lane's case evaluates its reference. The sines
  // of `pi` and `scheduled` are evaluated on the lanes.
  for (const std::string sweep : {"kinds", "pi", "scheduled"}) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, sweep);
    ASSERT_EQ(g.size(), 8u) << sweep;
    test::expect_on_lanes(ps, g, sweep, sweep != "kinds");
  }
  for (const LaneArch arch : test::archs()) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, "kinds");
    std::vector<const Simulator*> lanes;
    for (std::size_t j = 0; j < static_cast<std::size_t>(lane_width(arch)); ++j)
      lanes.push_back(&ps.simulators[g[j]]);
    const auto e = Ensemble::make(lanes, arch);
    ASSERT_NE(e, nullptr);
    EXPECT_FALSE(e->sources_on_lanes()) << to_string(arch);
  }
}

// Output disturbances (ensemble_references.toml, sweep `output`): in each ensemble, lanes whose
// sensor reads y_0 + d_0(t) (a sine; a step, with an exact sensor) beside lanes without one.
TEST(Ensemble, OutputDisturbancesMeasureOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_references");
  const std::vector<std::size_t> g = test::sweep_runs(ps, "output");
  ASSERT_EQ(g.size(), 8u);
  for (std::size_t start = 0; start < g.size(); start += 4) {  // each group of 4 mixes them
    std::size_t disturbed = 0;
    for (std::size_t j = start; j < start + 4; ++j)
      disturbed += !ps.simulators[g[j]].loop().output_disturbance.empty();
    EXPECT_EQ(disturbed, 2u) << "cases from " << start;
  }
  test::expect_on_lanes(ps, g, "output");
}

// Sensors slower than the step (ensemble_sensors.toml, sweeps `sampled*`): the lanes measure at
// the sensor's steps and hold the reading between them, which σ, a PI sampled less often and
// the high-gain observer's states read.
TEST(Ensemble, SampledSensorsMeasureOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_sensors");
  for (const std::string sweep : {"sampled", "sampled_hgo", "sampled_pi"}) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, sweep);
    ASSERT_EQ(g.size(), 8u) << sweep;
    const Sensor& sensor = ps.simulators[g[0]].loop().sensor;
    EXPECT_GT(sensor.sample_period_s(0), 1.5e-4) << sweep;
    // A new noise sample at each measurement in one sweep, one held over several in the others.
    EXPECT_EQ(sensor.noise_period_s(0) == 0.0, sweep == "sampled_hgo") << sweep;
    test::expect_on_lanes(ps, g, sweep);
  }
}

// Transfer functions in the chain (ensemble_transfer_function.toml): eight runs with a
// second-order one each (four low-pass, four biproper), and a sweep around a third-order one.
// The lanes step them with TransferFunction's calc_t (its coefficients a vector per lane).
TEST(Ensemble, TransferFunctionsRunOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_transfer_function");
  const std::vector<std::size_t> tf2 = test::runs_named(ps, "tf2_");
  ASSERT_EQ(tf2.size(), 8u);
  std::size_t biproper = 0;
  for (const std::size_t i : tf2) {
    const Filter& tf = *ps.simulators[i].loop().filters.at(1);
    EXPECT_EQ(tf.type_name(), "transfer_function");
    EXPECT_EQ(tf.num_states(), 2);
    biproper += tf.direct_feedthrough();
  }
  EXPECT_EQ(biproper, 4u);
  const std::vector<std::size_t> tf3 = test::sweep_runs(ps, "tf3");
  ASSERT_EQ(tf3.size(), 8u);
  EXPECT_EQ(ps.simulators[tf3[0]].loop().filters.at(1)->num_states(), 3);
  test::expect_on_lanes(ps, tf2, "tf2");
  test::expect_on_lanes(ps, tf3, "tf3");
}

// Surfaces (ensemble_surfaces.toml): eight runs with a linear surface each, of coefficients of
// its own; a sweep with noise, quantization and output disturbances of each channel's own and a
// sine reference (r and its derivative); a sweep on the error of channel 1. The lanes measure
// both channels and compute sigma with the lanes' surface (LaneSurface).
TEST(Ensemble, SurfacesMeasureBothChannelsOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_surfaces");
  const std::vector<std::size_t> lin = test::runs_named(ps, "lin_");
  std::set<std::vector<double>> coefficients;
  for (const std::size_t i : lin)
    coefficients.insert(std::get<std::vector<double>>(ps.study.runs[i].surface.params.at("c")));
  ASSERT_EQ(lin.size(), 8u);
  EXPECT_EQ(coefficients.size(), 8u);  // every lane its own
  const std::vector<std::size_t> noisy = test::sweep_runs(ps, "noisy");
  const std::vector<std::size_t> error1 = test::sweep_runs(ps, "error1");
  ASSERT_EQ(noisy.size(), 8u);
  ASSERT_EQ(error1.size(), 8u);
  const Simulator& n = ps.simulators[noisy[0]];
  EXPECT_EQ(n.loop().output_disturbance.size(), 2u);
  EXPECT_FALSE(n.loop().sensor.exact());
  test::expect_on_lanes(ps, lin, "lin");
  test::expect_on_lanes(ps, noisy, "noisy");
  test::expect_on_lanes(ps, error1, "error1");
}

// Sources on the lanes (ensemble_sources.toml): input disturbances, references and output
// disturbances with parameters drawn per case (sines; a chirp whose sweep ends inside the run in
// some lanes, a ramp and a step at times of each lane's own; square waves, and a reference and an
// output disturbance per channel; a sum as the reference and noise as the output disturbance).
// Every ensemble evaluates them on the lanes (LaneSource).
TEST(Ensemble, SourcesRunOnTheLanesAndGiveTheirScalarBits) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  const PreparedStudy ps = test::load_data("ensemble_sources");
  for (const std::string sweep : {"sine", "chirp", "square", "sum"}) {
    const std::vector<std::size_t> g = test::sweep_runs(ps, sweep);
    ASSERT_EQ(g.size(), 8u) << sweep;
    std::set<std::vector<double>> drawn;  // the input disturbance at 50 instants: each its own
    for (const std::size_t i : g) {
      std::vector<double> d;
      for (int j = 0; j < 50; ++j)
        d.push_back(ps.simulators[i].loop().input_disturbance.at(0)->evaluate(0.01 * j).value);
      drawn.insert(d);
    }
    EXPECT_EQ(drawn.size(), 8u) << sweep;
    test::expect_on_lanes(ps, g, sweep, true);
  }
  const ClosedLoop& square = ps.simulators[test::sweep_runs(ps, "square")[0]].loop();
  EXPECT_EQ(square.reference.size(), 2u);
  EXPECT_EQ(square.output_disturbance.size(), 2u);
}

// A plant whose aux signal reads its input (driven_plant.h; no built-in one does), with a sine
// input disturbance and a sine reference of each case's own on the lanes: each case's aux at its
// largest error is its own drive u + d(t), as in its scalar run (the lanes hand it to the case:
// to_case_input), and its metric signals, computed by the case (the plant has no lane path for
// them), read its own r(t).
TEST(Ensemble, LaneSourcesReachTheCasesAuxAndMetricSignals) {
  if (test::archs().empty()) GTEST_SKIP() << "no lane path on this CPU or build";
  std::vector<Simulator> sims;
  for (int l = 0; l < 8; ++l) {
    ClosedLoop loop;
    loop.plant = std::make_shared<test::DrivenPlant>(1.0 + 0.1 * l);
    loop.actuator = std::make_shared<IdealGain>();
    loop.controller = std::make_shared<Passive>(PassiveParams{.u0 = 0.2 * l});
    loop.input_disturbance = {std::make_shared<SineSource>(
        SineSourceParams{.amplitude = 1.0 + 0.3 * l, .frequency_hz = 2.0 + 0.25 * l})};
    loop.reference = {std::make_shared<SineSource>(
        SineSourceParams{.amplitude = 0.5, .frequency_hz = 1.0 + 0.1 * l})};
    RunSettings s;
    s.t_end_s = 0.5;
    s.step_s = 1e-3;
    sims.emplace_back(std::move(loop), s);
  }
  for (const LaneArch arch : test::archs()) {
    const auto w = static_cast<std::size_t>(lane_width(arch));
    for (std::size_t start = 0; start < sims.size(); start += w) {
      std::vector<const Simulator*> lanes;
      for (std::size_t j = start; j < start + w; ++j) lanes.push_back(&sims[j]);
      const auto e = Ensemble::make(lanes, arch);
      ASSERT_NE(e, nullptr) << to_string(arch);
      EXPECT_TRUE(e->sources_on_lanes()) << to_string(arch);
      EXPECT_TRUE(e->samples_on_lanes()) << to_string(arch);
      const std::vector<RunResult> got = e->run();
      for (std::size_t j = 0; j < w; ++j) {
        const RunResult want = lanes[j]->run(nullptr);
        ASSERT_EQ(want.metrics.aux_at_max.size(), 1u);
        EXPECT_NE(want.metrics.aux_at_max[0], 0.0);
        test::expect_same(*lanes[j], got[j], want,
                          std::string(to_string(arch)) + " case " + std::to_string(start + j));
      }
    }
  }
}

}  // namespace
}  // namespace vsclab
