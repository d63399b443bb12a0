// The general loop in study files: references as numbers, source tables, per-channel lists and
// sums; disturbances; the controller slot's surface; file paths; the new run keys in --set and
// sweeps; their echo in summary.json; the metrics a study may name; and a vector-measurement
// study (double integrator, linear surface, smc1) that loads and runs.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_support.h"
#include "loader_support.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"
#include "vsclab/core/source.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace {

namespace fs = std::filesystem;
using namespace vsclab;
using vsclab_test::at;
using vsclab_test::error_of;
using vsclab_test::load;

/// The double integrator x1' = x2, x2' = u (+ d), y = (x1, x2), from x0 = (1, -2), under smc1 on
/// σ = 1.5 (x1 − r) + (x2 − ṙ); `run_extra` is appended to its only run "r".
std::string di_study(const std::string& run_extra, const std::string& defaults_extra = "") {
  return "[study]\nname = \"di\"\n"
         "[defaults]\nt_end_s = 0.2\nstep_s = 1e-3\n"
         "plant = { type = \"double_integrator\", x0 = [1.0, -2.0] }\n"
         "controller = { type = \"smc1\", K = 5.0, u0 = 0.0, surface = { type = \"linear\", c = "
         "[1.5, 1.0] } }\n" +
         defaults_extra + "[[run]]\nname = \"r\"\n" + run_extra;
}

double param(const ComponentConfig& c, const std::string& key) {
  return std::get<double>(c.params.at(key));
}

fs::path loop_scratch(const std::string& what) { return vsclab_test::scratch("loop", what); }

RunOptions quiet_options() {
  RunOptions o;
  o.plots = false;
  o.quiet = true;
  o.threads = 1;
  return o;
}

/// The column `name` of a CSV file, as numbers.
std::vector<double> csv_column(const fs::path& file, const std::string& name) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto col =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  EXPECT_LT(col, header.size()) << name << " in " << line;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t k = 0; k <= col && std::getline(ls, cell, ','); ++k) {
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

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
