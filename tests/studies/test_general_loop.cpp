// The general loop in study files: references as numbers, source tables, per-channel lists and
// sums; disturbances; the controller slot's surface; unknown names; per-channel sensor lists;
// their --set and their echo in summary.json (more: test_general_loop_studies.cpp).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "general_loop_test_support.h"
#include "loader_support.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab_test {
namespace {

namespace fs = std::filesystem;
using namespace vsclab;

// ---------------------------------------------------------------------------------------------
TEST(LoopReference, ANumberIsTheRunSettingAndATableIsASourceMergedOverTheLayers) {
  const PreparedStudy number = load(di_study("reference = 0.25\n"));
  EXPECT_TRUE(number.study.runs[0].reference.empty());
  EXPECT_EQ(number.study.runs[0].settings.reference, 0.25);

  // [defaults] gives the source; --set all.reference.value changes its parameter, located there.
  const std::string text = di_study("", "reference = { type = \"constant\", value = 0.5 }\n");
  const PreparedStudy ps = load(text, {"all.reference.value=0.75"});
  const RunConfig& rc = ps.study.runs[0];
  ASSERT_EQ(rc.reference.size(), 1u);
  EXPECT_EQ(rc.reference[0].component.type, "constant");
  EXPECT_EQ(rc.reference[0].part, "reference");
  EXPECT_EQ(param(rc.reference[0].component, "value"), 0.75);
  EXPECT_EQ(rc.reference[0].component.locations.at("value"), "--set all.reference.value=0.75");
  EXPECT_EQ(rc.settings.reference, 0.0);  // a source reference is not the run setting
  // A number above a table replaces it, and a table with a type above a number replaces that.
  EXPECT_TRUE(load(text, {"all.reference=0.1"}).study.runs[0].reference.empty());
  EXPECT_EQ(
      load(di_study("reference = { type = \"constant\", value = 2.0 }\n", "reference = 0.1\n"))
          .study.runs[0]
          .reference.size(),
      1u);
}

TEST(LoopReference, ATypelessTableNeedsASourceInEffect) {
  const std::string text = di_study("", "reference = 0.5\n");
  EXPECT_EQ(error_of(text, {"all.reference.value=2"}),
            "--set all.reference.value=2: run \"r\", reference: a table without type sets "
            "parameters of the source in effect, but the reference in effect is the number 0.5 "
            "(set at " +
                at(text, "0.5") +
                "): give the source's type, e.g. reference = { type = \"sine\", amplitude = 1.0, "
                "frequency_hz = 1.0 }");
  const std::string none = di_study("reference = { value = 2.0 }\n");
  EXPECT_NE(error_of(none).find(at(none, "{ value") + ": run \"r\", reference: a table without "
                                                      "type sets parameters of the source in "
                                                      "effect, but no source is in effect"),
            std::string::npos)
      << error_of(none);
  const std::string text_value = di_study("reference = \"sine\"\n");
  EXPECT_NE(error_of(text_value).find("reference = \"sine\" must be a number, a source table"),
            std::string::npos)
      << error_of(text_value);
}

TEST(LoopReference, AListHasOneSourcePerChannelAndNumbersAreConstants) {
  const std::string text =
      di_study("reference = [0.5, { type = \"constant\", value = -0.25 }]\nt_end_s = 0.01\n");
  const PreparedStudy ps = load(text);
  const RunConfig& rc = ps.study.runs[0];
  ASSERT_EQ(rc.reference.size(), 2u);
  EXPECT_EQ(rc.reference[0].part, "reference[1]");
  EXPECT_EQ(rc.reference[0].component.type, "constant");
  EXPECT_EQ(param(rc.reference[0].component, "value"), 0.5);
  EXPECT_EQ(rc.reference[0].component.locations.at("value"), at(text, "0.5"));
  EXPECT_EQ(rc.reference[1].part, "reference[2]");
  EXPECT_EQ(param(rc.reference[1].component, "value"), -0.25);
  const fs::path d = loop_scratch("list");
  ASSERT_TRUE(run_study(ps, d, quiet_options()).all_ok());
  for (double r : csv_column(d / "r.csv", "reference_0")) EXPECT_EQ(r, 0.5);
  for (double r : csv_column(d / "r.csv", "reference_1")) EXPECT_EQ(r, -0.25);
  fs::remove_all(d);
  // A bad entry is named by its index.
  const std::string bad = di_study("reference = [0.5, true]\n");
  EXPECT_NE(error_of(bad).find(": run \"r\": reference[2] = true must be a number (a constant "
                               "source) or a source table"),
            std::string::npos)
      << error_of(bad);
  EXPECT_NE(error_of(di_study("reference = []\n")).find("reference = [] must list one source"),
            std::string::npos);
}

// The sum is built by the loader from its terms (SumSource, core/sources/sum_source.h).
TEST(LoopReference, ASumIsBuiltFromItsTermsRecursively) {
  const std::string text = di_study(
      "t_end_s = 0.01\nreference = { type = \"sum\", terms = [1.0, { type = \"constant\", value "
      "= 0.5 }, { type = \"sum\", terms = [0.125] }] }\n");
  const PreparedStudy ps = load(text);
  const RunConfig& rc = ps.study.runs[0];
  ASSERT_EQ(rc.reference.size(), 1u);
  ASSERT_EQ(rc.reference[0].terms.size(), 3u);
  EXPECT_EQ(rc.reference[0].terms[1].part, "reference.terms[2]");
  ASSERT_EQ(rc.reference[0].terms[2].terms.size(), 1u);
  EXPECT_EQ(rc.reference[0].terms[2].terms[0].part, "reference.terms[3].terms[1]");
  const fs::path d = loop_scratch("sum");
  ASSERT_TRUE(run_study(ps, d, quiet_options()).all_ok());
  // One source for two channels: channel 1 follows its derivative (0 for constants).
  for (double r : csv_column(d / "r.csv", "reference_0")) EXPECT_EQ(r, 1.625);
  for (double r : csv_column(d / "r.csv", "reference_1")) EXPECT_EQ(r, 0.0);
  const auto j = nlohmann::json::parse(std::ifstream(d / "summary.json"));
  const auto& ref = j["runs"][0]["components"]["reference"];
  EXPECT_EQ(ref["type"], "sum");
  EXPECT_EQ(ref["terms"][1]["params"]["value"], 0.5);
  EXPECT_EQ(ref["terms"][2]["terms"][0]["params"]["value"], 0.125);
  fs::remove_all(d);

  const std::string no_terms = di_study("reference = { type = \"sum\" }\n");
  EXPECT_NE(error_of(no_terms).find("run \"r\", reference (sum): a sum needs terms = [...]"),
            std::string::npos)
      << error_of(no_terms);
  const std::string terms_elsewhere =
      di_study("reference = { type = \"constant\", terms = [1.0] }\n");
  EXPECT_EQ(error_of(terms_elsewhere), at(terms_elsewhere, "[1.0]") +
                                           ": run \"r\", reference (constant): terms is a key of a "
                                           "sum source only");
}

TEST(LoopDisturbance, InputAndOutputAreLayeredSourcesNumbersIncluded) {
  const std::string text = di_study("disturbance = { output = [0.0, 0.125] }\nt_end_s = 0.01\n",
                                    "disturbance = { input = 0.25 }\n");
  const PreparedStudy ps = load(text);
  const RunConfig& rc = ps.study.runs[0];
  ASSERT_EQ(rc.input_disturbance.size(), 1u);
  EXPECT_EQ(rc.input_disturbance[0].part, "disturbance.input");
  EXPECT_EQ(param(rc.input_disturbance[0].component, "value"), 0.25);
  ASSERT_EQ(rc.output_disturbance.size(), 2u);
  EXPECT_EQ(rc.output_disturbance[1].part, "disturbance.output[2]");
  const fs::path d = loop_scratch("disturbance");
  ASSERT_TRUE(run_study(ps, d, quiet_options()).all_ok());
  for (double v : csv_column(d / "r.csv", "d_input")) EXPECT_EQ(v, 0.25);
  for (double v : csv_column(d / "r.csv", "d_output_1")) EXPECT_EQ(v, 0.125);
  const auto j = nlohmann::json::parse(std::ifstream(d / "summary.json"));
  const auto& dist = j["runs"][0]["components"]["disturbance"];
  EXPECT_EQ(dist["input"]["type"], "constant");
  ASSERT_TRUE(dist["output"].is_array());
  EXPECT_EQ(dist["output"][1]["params"]["value"], 0.125);
  fs::remove_all(d);
  // --set reaches a single source table's key (a number is not a table to add keys to).
  const std::string table = di_study("", "disturbance = { input = { type = \"constant\" } }\n");
  EXPECT_EQ(param(load(table, {"r.disturbance.input.value=0.5"})
                      .study.runs[0]
                      .input_disturbance[0]
                      .component,
                  "value"),
            0.5);
  EXPECT_NE(error_of(text, {"r.disturbance.input.value=0.5"})
                .find("the disturbance.input in effect is the number 0.25 (set at " +
                      at(text, "0.25") + ")"),
            std::string::npos);
  const std::string typo = di_study("disturbance = { inptu = 0.3 }\n");
  EXPECT_NE(error_of(typo).find("run \"r\", disturbance: unknown key \"inptu\" (did you mean "
                                "\"input\"?); allowed keys: input, output"),
            std::string::npos)
      << error_of(typo);
  // An empty list is no disturbance.
  EXPECT_TRUE(
      load(di_study("disturbance = { input = [] }\n")).study.runs[0].input_disturbance.empty());
}

TEST(LoopSurface, ASlotKeyMergedOverTheLayersWhateverTheLaw) {
  // super_twisting replaces smc1 in the run; the surface of [defaults] stays (a key of the slot).
  const std::string text = di_study("controller = { type = \"super_twisting\", u0 = 0.0 }\n");
  const PreparedStudy ps = load(text, {"all.controller.surface.c=[2.0, 1.0]"});
  const RunConfig& rc = ps.study.runs[0];
  EXPECT_EQ(rc.controller.type, "super_twisting");
  EXPECT_EQ(rc.surface.type, "linear");
  EXPECT_EQ(std::get<std::vector<double>>(rc.surface.params.at("c")),
            (std::vector<double>{2.0, 1.0}));
  EXPECT_EQ(rc.surface.locations.at("c"), "--set all.controller.surface.c=[2.0, 1.0]");
  ASSERT_TRUE(ps.simulators[0].loop().surface);
  EXPECT_EQ(ps.simulators[0].loop().surface->type_name(), "linear");
  // No surface: none (the default σ = y_m,0 − r_0).
  const std::string plain =
      "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nt_end_s = 0.01\n"
      "plant = { type = \"mass_spring_damper\" }\n"
      "controller = { type = \"smc1\" }\n";
  EXPECT_EQ(load(plain).study.runs[0].surface.type, "");
  EXPECT_FALSE(load(plain).simulators[0].loop().surface);
}

TEST(LoopSurface, ALengthThatIsNotTheMeasurementsIsRefusedAtItsKey) {
  const std::string text = di_study("controller = { surface = { c = [1.5] } }\n");
  EXPECT_EQ(error_of(text),
            at(text, "c = [1.5]") +
                ": run \"r\", controller.surface (linear): c = [1.5] must have one coefficient per "
                "measured channel: the plant has 2 output(s), c has 1; the plant "
                "(double_integrator) measures x1 [x1 unit] (first state), x2 [x1 unit/s] (second "
                "state, x1')");
}

TEST(LoopSurface, OnALawThatActsOnTheMeasurementItIsRefusedAtTheSurface) {
  const std::string text = di_study("controller = { type = \"pi\" }\n");
  EXPECT_EQ(error_of(text),
            at(text, "{ type = \"linear\"") +
                ": run \"r\", controller.surface (linear): closed loop: the controller (pi) acts "
                "on the measurement, not on a sliding variable: a surface is for laws that act on "
                "sigma (smc1, super_twisting, vsc2, ...)");
}

TEST(LoopNames, UnknownSourcesAndSurfacesListTheKnownOnesAndMentionPlugIns) {
  const std::string hint =
      "; plug-ins add components: [study] plugins = [\"libmine.so\"] or vsclab --plugin FILE";
  const std::string source = di_study("reference = { type = \"konstant\" }\n");
  const std::string e = error_of(source);
  EXPECT_EQ(e.rfind(at(source, "\"konstant\"") + ": run \"r\", reference: unknown source "
                                                 "\"konstant\" (did you mean \"constant\"?); "
                                                 "known sources: ",
                    0),
            0u)
      << e;
  // Every registered source is listed (more come with the sources of issue #13).
  for (const auto& name : builtin_catalog().sources.names())
    EXPECT_NE(e.find(name), std::string::npos) << name << " in " << e;
  EXPECT_NE(e.find(hint), std::string::npos) << e;
  const std::string surface = di_study("controller = { surface = { type = \"linaer\" } }\n");
  EXPECT_EQ(error_of(surface),
            at(surface, "\"linaer\"") +
                ": run \"r\", controller.surface: unknown surface \"linaer\" (did you mean "
                "\"linear\"?); known surfaces: error, linear" +
                hint);
}

TEST(LoopSensor, APerChannelListOfAnotherLengthIsRefusedAtItsKey) {
  const std::string text = di_study("sensor = { amplitude = [1e-3, 1e-3, 1e-3] }\n");
  EXPECT_EQ(error_of(text),
            at(text, "amplitude") +
                ": run \"r\", sensor (sensor): amplitude = [0.001, 0.001, 0.001] must have 1 "
                "value (every channel) or 2 (one per plant output); it has 3; the plant "
                "(double_integrator) measures x1 [x1 unit] (first state), x2 [x1 unit/s] (second "
                "state, x1')");
  // One value for every channel, or one per channel.
  EXPECT_EQ(error_of(di_study("sensor = { amplitude = 1e-3, quantization_step = [0.0, 1e-3] }\n")),
            "");
}

}  // namespace
}  // namespace vsclab_test
