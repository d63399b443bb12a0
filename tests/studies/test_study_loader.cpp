// The study loader in process: every error at the location of the layer that set the key (the
// file's line and column, a --set, a sweep case), the controller slot read through its schema,
// component checks blamed on the component that failed, unknown names that mention plug-ins,
// and --set values and sweep cases as typed TOML values.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "loader_support.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace {

using namespace vsclab;
using vsclab_test::at;
using vsclab_test::error_of;
using vsclab_test::load;

/// A mass-spring-damper under PI; `run_extra` is appended to its only run "r", `controller` is
/// the controller of [defaults].
std::string study(const std::string& run_extra,
                  const std::string& controller = "{ type = \"pi\", kp = 300.0, ki = 2000.0 }") {
  return "[study]\nname = \"s\"\n"
         "[defaults]\nt_end_s = 0.05\nstep_s = 1e-4\nreference = 0.01\n"
         "plant = { type = \"mass_spring_damper\" }\n"
         "controller = " +
         controller + "\n[[run]]\nname = \"r\"\n" + run_extra;
}

TEST(LoaderLocations, TheFilterWhoseCheckFailsIsBlamedAmongTwoOfTheSameType) {
  // The leading coefficient a0 = 0 is refused by TransferFunction's constructor, not by its schema.
  const std::string good =
      "{ type = \"transfer_function\", numerator = [1.0], denominator = [0.01, 1.0] }";
  const std::string bad =
      "{ type = \"transfer_function\", numerator = [1.0], denominator = [0.0, 1.0] }";
  const std::string second_bad = study("filters = [\n  " + good + ",\n  " + bad + ",\n]\n");
  EXPECT_EQ(
      error_of(second_bad),
      at(second_bad, "denominator = [0.0, 1.0]") +
          ": run \"r\", filters[2] (transfer_function): denominator = [0, 1] must have a non-zero "
          "leading coefficient a0");
  const std::string first_bad = study("filters = [\n  " + bad + ",\n  " + good + ",\n]\n");
  EXPECT_EQ(
      error_of(first_bad),
      at(first_bad, "denominator = [0.0, 1.0]") +
          ": run \"r\", filters[1] (transfer_function): denominator = [0, 1] must have a non-zero "
          "leading coefficient a0");
}

TEST(LoaderLocations, ACrossFieldRuleIsReportedWhereItsKeyWasSet) {
  const std::string text = study("controller = { u_min = 1.5, u_max = -1.5 }\n");
  EXPECT_EQ(error_of(text),
            at(text, "u_min = 1.5") +
                ": run \"r\", controller (pi): u_min = 1.5 must satisfy u_min < u_max "
                "(u_max = -1.5)");
}

TEST(LoaderSlot, ABadSamplePeriodIsReportedAtItsKey) {
  std::string text = study("controller = { sample_period_s = 1.5e-4 }\n");
  EXPECT_EQ(error_of(text),
            at(text, "sample_period_s = 1.5e-4") +
                ": run \"r\", controller (pi): sample_period_s = 0.00015 must be a positive "
                "integer multiple of step_s = 0.0001 s");
  text = study("controller = { sample_period_s = -1e-3 }\n");
  EXPECT_EQ(error_of(text),
            at(text, "sample_period_s = -1e-3") +
                ": run \"r\", controller (pi): sample_period_s = -0.001 must be >= 0 (s)");
  text = study("controller = { sample_period_s = \"fast\" }\n");
  EXPECT_NE(error_of(text).find(
                at(text, "sample_period_s") +
                ": run \"r\", controller (pi): sample_period_s = \"fast\" has the wrong type"),
            std::string::npos)
      << error_of(text);
  // Set in [defaults], reported there for the run that uses it.
  text = study("", "{ type = \"pi\", kp = 300.0, sample_period_s = 2.5e-4 }");
  EXPECT_EQ(error_of(text).rfind(
                at(text, "sample_period_s = 2.5e-4") + ": run \"r\", controller (pi): ", 0),
            0u)
      << error_of(text);
  // Set by --set: the override is named.
  EXPECT_EQ(error_of(study(""), {"r.controller.sample_period_s=1.5e-4"}),
            "--set r.controller.sample_period_s=1.5e-4: run \"r\", controller (pi): "
            "sample_period_s = 0.00015 must "
            "be a positive integer multiple of step_s = 0.0001 s");
}

TEST(LoaderSlot, SlotKeysAreListedWithTheLawsAndHoldAcrossATypeChange) {
  const std::string typo = study("controller = { sample_periods = 1e-3 }\n");
  EXPECT_EQ(error_of(typo),
            at(typo, "sample_periods") +
                ": run \"r\", controller (pi): unknown key \"sample_periods\" (did you mean "
                "\"sample_period_s\"?); allowed keys: type, surface, sample_period_s, kp, ki, u0, "
                "u_min, u_max, anti_windup");
  // The slot belongs to the loop, not to the law: a run that changes the law keeps the period.
  const std::string text = study("controller = { type = \"smc1\", K = 5.0 }\n",
                                 "{ type = \"pi\", kp = 300.0, sample_period_s = 1e-3 }");
  const PreparedStudy ps = load(text);
  const RunConfig& rc = ps.study.runs.at(0);
  EXPECT_EQ(rc.controller.type, "smc1");
  EXPECT_EQ(rc.controller_slot.sample_period_s, 1e-3);
  EXPECT_EQ(rc.controller_slot_config.locations.at("sample_period_s"),
            at(text, "sample_period_s = 1e-3"));
  EXPECT_EQ(rc.controller.params.count("sample_period_s"), 0u);  // not a parameter of the law
  EXPECT_EQ(rc.controller.params.count("kp"), 0u);               // the old law's keys are dropped
}

TEST(LoaderLocations, TheSimulatorsChecksNameTheKeyOfTheirTable) {
  std::string text = study("t_end_s = 0.05005\n");
  EXPECT_EQ(error_of(text),
            at(text, "t_end_s = 0.05005") +
                ": run \"r\", run settings (run): t_end_s - t0_s = 0.05005 must be a positive "
                "integer multiple of step_s = 0.0001 s");
  text = study("record_period_s = 1.5e-4\n");
  EXPECT_EQ(
      error_of(text).rfind(
          at(text, "record_period_s") + ": run \"r\", run settings (run): record_period_s", 0),
      0u)
      << error_of(text);
  text = study("t_eval_start_s = 1.0\n");
  EXPECT_EQ(error_of(text),
            at(text, "t_eval_start_s") +
                ": run \"r\", run settings (run): t_eval_start_s = 1 must be in [t0_s, t_end_s) = "
                "[0, 0.05) s");
  text = study(
      "sensor = { sample_period_s = 1e-3, noise = \"uniform\", amplitude = 1e-4, noise_period_s = "
      "1.5e-4 }\n");
  EXPECT_EQ(error_of(text),
            at(text, "noise_period_s") +
                ": run \"r\", sensor (sensor): noise_period_s = 0.00015 must be a positive integer "
                "multiple of step_s = 0.0001 s");
}

TEST(LoaderNames, AnUnknownComponentNameSaysThatPlugInsAddComponents) {
  const std::string hint =
      "; plug-ins add components: [study] plugins = [\"libmine.so\"] or vsclab --plugin FILE";
  std::string text = study("controller = { type = \"vsc3\" }\n");
  EXPECT_EQ(error_of(text),
            at(text, "\"vsc3\"") +
                ": run \"r\", controller: unknown controller \"vsc3\" (did you mean \"vsc2\"?); "
                "known controllers: hgo_vsc, passive, pi, smc1, smc1_implicit, super_twisting, "
                "super_twisting_implicit, vsc2" +
                hint);
  text = study("plant = { type = \"msd\" }\n");
  EXPECT_NE(error_of(text).find("unknown plant \"msd\""), std::string::npos) << error_of(text);
  EXPECT_NE(error_of(text).find(hint), std::string::npos) << error_of(text);
  text = study("filters = [{ type = \"lagg\" }]\n");
  EXPECT_NE(error_of(text).find("run \"r\", filters[1]: unknown filter \"lagg\""),
            std::string::npos)
      << error_of(text);
  EXPECT_NE(error_of(text).find(hint), std::string::npos) << error_of(text);
  text = study("actuator = { type = \"gain\" }\n");
  EXPECT_NE(error_of(text).find("unknown actuator \"gain\""), std::string::npos) << error_of(text);
  EXPECT_NE(error_of(text).find(hint), std::string::npos) << error_of(text);
}

TEST(LoaderSet, ValuesAreTomlValuesAndAnythingElseIsAString) {
  const PreparedStudy ps = load(
      study(""), {"r.controller.kp=350", "all.stepper=midpoint",
                  "r.filters=[{ type = \"first_order_lag\", tau_s = 0.01 }]", "r.sensor.seed=3"});
  const RunConfig& rc = ps.study.runs.at(0);
  EXPECT_EQ(std::get<double>(rc.controller.params.at("kp")), 350.0);
  EXPECT_EQ(rc.settings.stepper, "midpoint");
  ASSERT_EQ(rc.filters.size(), 1u);
  EXPECT_EQ(std::get<double>(rc.filters[0].params.at("tau_s")), 0.01);
  EXPECT_EQ(rc.sensor.seed, 3);
  EXPECT_EQ(rc.controller.locations.at("kp"), "--set r.controller.kp=350");
  // Not a TOML value: the text itself, quotes and all, is the string.
  EXPECT_EQ(error_of(study(""), {"r.stepper=mid\"point"}),
            "--set r.stepper=mid\"point: run \"r\": stepper = \"mid\"point\" must be one of: "
            "euler, midpoint, rk4 "
            "(did you mean \"midpoint\"?)");
  EXPECT_EQ(
      error_of(study(""), {"r.controller..kp=1"}),
      "--set r.controller..kp=1: \"controller..kp\" is not a dotted key (names joined by '.', e.g. "
      "controller.V)");
  EXPECT_EQ(error_of(study(""), {"r.description=x"}),
            "--set r.description=x: \"description\" cannot be overridden from the command line");
}

/// The study with a sweep of run "r" over `grid_and_random` (TOML lines after `[[sweep]]`).
std::string sweep_study(const std::string& sweep, const std::string& run_extra = "") {
  return study(run_extra) + "[[sweep]]\nname = \"w\"\nbase = \"r\"\nsignals = false\n" + sweep;
}

TEST(LoaderSweep, CasesCarryTheGridsValuesAndTheDrawsExactly) {
  const PreparedStudy ps =
      load(sweep_study("draws = 3\n[sweep.grid]\n\"controller.kp\" = [0.30000000000000004, "
                       "300]\n\"stepper\" = [\"euler\", \"rk4\"]\n"
                       "[sweep.random]\n\"controller.ki\" = { uniform = [1000, 3000] "
                       "}\n\"sensor.seed\" = { integers = [1, 9] }\n"));
  const SweepConfig& sc = ps.study.sweeps.at(0);
  ASSERT_EQ(sc.keys,
            (std::vector<std::string>{"controller.kp", "stepper", "controller.ki", "sensor.seed"}));
  ASSERT_EQ(sc.runs.size(), 2u * 2u * 3u);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const RunConfig& rc = ps.study.runs[sc.runs[c]];
    EXPECT_EQ(std::get<double>(rc.controller.params.at("kp")), c < 6 ? 0.1 + 0.2 : 300.0);
    EXPECT_EQ(rc.settings.stepper, (c / 3) % 2 == 0 ? "euler" : "rk4");
    const double ki = std::get<double>(rc.controller.params.at("ki"));
    EXPECT_GE(ki, 1000.0);
    EXPECT_LT(ki, 3000.0);
    EXPECT_EQ(fmt::format("{}", ki),
              sc.values[c][2]);  // the table shows the value the case runs with
    EXPECT_EQ(std::to_string(rc.sensor.seed), sc.values[c][3]);
    EXPECT_GE(rc.sensor.seed, 1);
    EXPECT_LE(rc.sensor.seed, 9);
  }
}

TEST(LoaderSweep, ARelativeDrawFindsASlotKeyOfTheBaseRun) {
  // A spread of 0 keeps the base run's value, which must therefore be found in the slot.
  const PreparedStudy ps = load(sweep_study(
      "draws = 2\n[sweep.random]\n\"controller.sample_period_s\" = { uniform_rel = 0.0 }\n",
      "controller = { sample_period_s = 1e-3 }\n"));
  const SweepConfig& sc = ps.study.sweeps.at(0);
  ASSERT_EQ(sc.runs.size(), 2u);
  for (std::size_t i : sc.runs) EXPECT_EQ(ps.study.runs[i].controller_slot.sample_period_s, 1e-3);
}

TEST(LoaderSweep, KeysThatCannotBeOneRunKeyAreRefused) {
  std::string text = sweep_study("[sweep.grid]\n\"controller\" = [1]\n\"controller.kp\" = [1.0]\n");
  EXPECT_EQ(error_of(text),
            at(text, "[sweep.grid]") +
                ": sweep \"w\": grid and random keys must be run keys such as \"controller.V\": "
                "\"controller.kp\" conflicts with another key of the sweep");
  text = sweep_study("[sweep.grid]\n\"controller..kp\" = [1.0]\n");
  EXPECT_NE(error_of(text).find("\"controller..kp\" has an empty part"), std::string::npos)
      << error_of(text);
  text = sweep_study("[sweep.grid]\n\"filter1.type\" = [\"integrator\"]\n",
                     "filters = [{ type = \"first_order_lag\" }]\n");
  EXPECT_NE(error_of(text).find("\"filter1.type\" would change the type of the base run's filter"),
            std::string::npos)
      << error_of(text);
}

TEST(LoaderSweep, ACasesSlotPeriodErrorNamesTheCase) {
  const std::string text =
      sweep_study("[sweep.grid]\n\"controller.sample_period_s\" = [1e-3, 1.5e-4]\n");
  EXPECT_EQ(error_of(text),
            at(text, "[sweep.grid]") +
                " (sweep \"w\", case 1: controller.sample_period_s = 0.00015): run \"w_001\", "
                "controller (pi): sample_period_s = 0.00015 must be a positive integer multiple of "
                "step_s = 0.0001 s");
}

}  // namespace
