// The `vsclab` command line: listings, and bad input refused with exit code 2, a message naming
// file, line, key, value and rule, and no result files left behind.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.h"

namespace {

namespace fs = std::filesystem;

using Result = vsclab_test::CliResult;

Result run(const std::string& args) { return vsclab_test::cli(args); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsclab_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// A small valid pantograph study, with `extra` appended to its only run.
  fs::path study(const std::string& run_extra, const std::string& head = "") {
    const fs::path f = dir_ / "s.toml";
    std::ofstream(f) << head
                     << "[study]\nname = \"s\"\n\n[[run]]\nname = \"r\"\nt_end_s = 0.2\nstep_s = "
                        "1e-4\nreference = 100.0\n"
                        "plant = { type = \"pantograph\" }\nfilters = [{ type = \"integrator\" }]\n"
                        "saturation = { upper = 0.0 }\n"
                     << run_extra;
    return f;
  }
  Result run_study(const fs::path& f, const std::string& more = "") {
    return run("run " + f.string() + " --out " + (dir_ / "out").string() + " --no-plots --quiet " +
               more);
  }
  bool output_left() const { return fs::exists(dir_ / "out"); }
  fs::path dir_;
};

constexpr const char* kController = "controller = { type = \"vsc2\", V = 3000.0, beta = 0.9 }\n";

TEST_F(Cli, ListShowsEveryBuiltIn) {
  const Result r = run("list");
  EXPECT_EQ(r.code, 0);
  for (const char* n :
       {"pantograph", "mass_spring_damper", "ideal_gain", "second_order", "integrator",
        "first_order_lag", "transfer_function", "vsc2", "pi", "passive"})
    EXPECT_NE(r.out.find(n), std::string::npos) << n;
  const Result c = run("list controllers");
  EXPECT_EQ(c.code, 0);
  EXPECT_EQ(c.out.find("pantograph"), std::string::npos);
  EXPECT_EQ(run("list gizmos").code, 2);
}

TEST_F(Cli, DescribePrintsParameters) {
  const Result r = run("describe vsc2");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("beta"), std::string::npos);
  EXPECT_NE(r.out.find("must be in (0.5, 1)"), std::string::npos);
  EXPECT_NE(run("describe pantograph").out.find("m2_kg"), std::string::npos);
  EXPECT_NE(run("describe run").out.find("t_eval_start_s"), std::string::npos);
  const Result bad = run("describe vsc3");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("did you mean \"vsc2\""), std::string::npos) << bad.out;
}

/// The lines of `text` that start with `prefix`.
std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
  return lines;
}

TEST_F(Cli, DescribeListsTheControllerSlotKeysAndTheRules) {
  const Result vsc2 = run("describe vsc2");
  ASSERT_EQ(vsc2.code, 0) << vsc2.out;
  const std::size_t slot = vsc2.out.find("slot keys (any controller):");
  ASSERT_NE(slot, std::string::npos) << vsc2.out;
  EXPECT_NE(vsc2.out.find("  sample_period_s ", slot), std::string::npos) << vsc2.out;
  EXPECT_NE(vsc2.out.find("must be >= 0 (s)", slot), std::string::npos) << vsc2.out;
  const Result pi = run("describe pi");
  EXPECT_NE(pi.out.find("\n  rules: u_min < u_max\n"), std::string::npos) << pi.out;
  EXPECT_EQ(vsc2.out.find("rules:"), std::string::npos) << vsc2.out;  // vsc2 has none
  EXPECT_EQ(run("describe pantograph").out.find("slot keys"), std::string::npos);
}

TEST_F(Cli, DescribeListsThePlantsOutputs) {
  const Result msd = run("describe mass_spring_damper");
  ASSERT_EQ(msd.code, 0) << msd.out;
  EXPECT_NE(msd.out.find("\n  outputs (the measured channels; a run's CSV: y_<channel>, "
                         "y_measured_<channel>, reference_<channel>):\n"
                         "    0  x  m    position of the mass\n"
                         "    1  v  m/s  velocity of the mass x'\n"),
            std::string::npos)
      << msd.out;
  const Result p = run("describe pantograph");
  EXPECT_NE(p.out.find("\n  outputs (the measured channel; a run's CSV: y, y_measured, "
                       "reference):\n    0  lambda  N  contact force, eq. (4)\n"),
            std::string::npos)
      << p.out;
  EXPECT_NE(run("describe double_integrator").out.find("    1  x2  x1 unit/s  second state"),
            std::string::npos);
}

TEST_F(Cli, ListAndDescribeShowSourcesAndSurfaces) {
  const Result all = run("list");
  ASSERT_EQ(all.code, 0) << all.out;
  const std::size_t sources = all.out.find("\nsources:\n"),
                    surfaces = all.out.find("\nsurfaces:\n");
  ASSERT_NE(sources, std::string::npos) << all.out;
  ASSERT_NE(surfaces, std::string::npos) << all.out;
  for (const char* n : {"  constant ", "  sum ", "  sine ", "  table "})
    EXPECT_NE(all.out.find(n, sources), std::string::npos) << n;
  for (const char* n : {"  error ", "  linear "})
    EXPECT_NE(all.out.find(n, surfaces), std::string::npos) << n;
  const Result only_sources = run("list sources");
  EXPECT_EQ(only_sources.code, 0);
  EXPECT_EQ(only_sources.out.rfind("sources:\n", 0), 0u) << only_sources.out;
  EXPECT_EQ(only_sources.out.find("surfaces:"), std::string::npos) << only_sources.out;
  EXPECT_EQ(only_sources.out.find("controllers:"), std::string::npos) << only_sources.out;
  const Result only_surfaces = run("list surfaces");
  EXPECT_EQ(only_surfaces.out, "surfaces:\n" + all.out.substr(surfaces + 11));
  // describe: the parameters, as for other components.
  const Result linear = run("describe linear");
  ASSERT_EQ(linear.code, 0) << linear.out;
  EXPECT_EQ(linear.out.rfind("linear (surface, built-in)\n", 0), 0u) << linear.out;
  EXPECT_EQ(lines_starting(linear.out, "  c ").size(), 1u) << linear.out;
  EXPECT_NE(linear.out.find("list of reals"), std::string::npos) << linear.out;
  const Result sine = run("describe sine");
  ASSERT_EQ(sine.code, 0) << sine.out;
  EXPECT_EQ(sine.out.rfind("sine (source, built-in)\n", 0), 0u) << sine.out;
  ASSERT_EQ(lines_starting(sine.out, "  frequency_hz ").size(), 1u) << sine.out;
  EXPECT_NE(lines_starting(sine.out, "  frequency_hz ")[0].find("must be > 0"), std::string::npos)
      << sine.out;
  // A controller's listing names its slot's surface table.
  EXPECT_NE(run("describe smc1").out.find("surface = { type = \"<surface>\", ... }"),
            std::string::npos);
  const Result typo = run("describe linaer");
  EXPECT_EQ(typo.code, 2);
  EXPECT_NE(typo.out.find("did you mean \"linear\""), std::string::npos) << typo.out;
}

TEST_F(Cli, DescribeOffersTheSurfaceTableOnlyToLawsThatActOnSigma) {
  // pi acts on the measurement: the loader refuses a surface on it, so describe offers none.
  const Result pi = run("describe pi");
  ASSERT_EQ(pi.code, 0) << pi.out;
  EXPECT_EQ(pi.out.find("surface = {"), std::string::npos) << pi.out;
  EXPECT_NE(pi.out.find("no surface table: the law acts on the measurement"), std::string::npos)
      << pi.out;
  const Result smc1 = run("describe smc1");  // a law on sigma
  EXPECT_NE(smc1.out.find("(the law acts on sigma): surface = {"), std::string::npos) << smc1.out;
}

TEST_F(Cli, DescribeColumnsAreAsWideAsTheirContent) {
  // pi's ki has the unit "command unit / (output unit s)": every row's default still starts
  // under the header's "default", the slot block's too.
  const Result r = run("describe pi");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto header = lines_starting(r.out, "  parameter ");
  ASSERT_EQ(header.size(), 1u) << r.out;
  const std::size_t col = header[0].find("default");
  const std::pair<const char*, const char*> rows[] = {
      {"  kp ", "1 "}, {"  ki ", "10 "}, {"  u_max ", "inf "}, {"  sample_period_s ", "0 "}};
  for (const auto& [row, value] : rows) {
    const auto lines = lines_starting(r.out, row);
    ASSERT_EQ(lines.size(), 1u) << row << "\n" << r.out;
    EXPECT_EQ(lines[0].substr(col, std::string(value).size()), value) << lines[0];
    EXPECT_EQ(lines[0][col - 1], ' ') << lines[0];
  }
}

TEST_F(Cli, RunLinesAlignOnTheLongestRunName) {
  const std::string long_name = "a_run_with_a_name_of_36_characters_x";
  const fs::path f = study(std::string(kController) + "[[run]]\nname = \"" + long_name +
                           "\"\nt_end_s = 0.1\nplant = { type = \"mass_spring_damper\" }\n"
                           "controller = { type = \"pi\" }\n");
  const Result r =
      run("run " + f.string() + " --out " + (dir_ / "out").string() + " --no-plots -j 1");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto short_line = lines_starting(r.out, "r ");
  const auto long_line = lines_starting(r.out, long_name + " ");
  ASSERT_EQ(short_line.size(), 1u) << r.out;
  ASSERT_EQ(long_line.size(), 1u) << r.out;
  EXPECT_EQ(short_line[0].find(" ok "), long_name.size() + 4) << r.out;
  EXPECT_EQ(long_line[0].find(" ok "), long_name.size() + 4) << r.out;
  EXPECT_EQ(short_line[0].find(" steps "), long_line[0].find(" steps ")) << r.out;
}

TEST_F(Cli, HelpEverywhere) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_NE(run("run --help").out.find("--set"), std::string::npos);
  EXPECT_EQ(run("").code, 2);
}

TEST_F(Cli, AnUnknownCommandIsNamedWithTheCommands) {
  // CLI11 alone says "A subcommand is required".
  const std::pair<std::string, std::string> cases[] = {{"rnu s.toml", "rnu"},
                                                       {"--plugin run.so lst", "lst"}};
  for (const auto& [args, word] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find("vsclab: error: \"" + word +
                         "\" is not a command; commands: run (or sweep), tune, analyze, "
                         "falsify, list, describe (vsclab --help)"),
              std::string::npos)
        << args << ": " << r.out;
  }
  // A command is left to CLI11's own message: what it lacks.
  EXPECT_NE(run("run").out.find("study is required"), std::string::npos);
}

TEST_F(Cli, ValidStudyWritesCompleteResults) {
  const Result r = run_study(study(kController));
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path out = dir_ / "out";
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "r.csv"));
  EXPECT_TRUE(fs::exists(out / "report.md"));
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().extension(), ".part") << e.path();
  const auto j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  EXPECT_EQ(j["study"], "s");
  ASSERT_EQ(j["runs"].size(), 1u);
  EXPECT_EQ(j["runs"][0]["name"], "r");
  EXPECT_EQ(j["runs"][0]["status"], "ok");
  EXPECT_TRUE(j["runs"][0]["reason"].is_null());
  EXPECT_TRUE(j["runs"][0]["metrics"]["max_abs_error"].is_number());
  EXPECT_TRUE(j["runs"][0]["metrics"]["rms_error"].is_number());
  EXPECT_EQ(j["runs"][0]["files"]["signals"], "r.csv");
  // The CSV (docs/metrics.md, "CSV signals"): a header of the chain's signals, then the
  // pantograph's aux signals, and one row per step, decimation 1: 0.2 s / 1e-4 s + 1 = 2001 rows.
  std::ifstream csv(out / "r.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line,
            "t,reference,y_measured,y,command,filter1,actuator,plant_input,speed_m_s,speed_kmh,"
            "position_m,span_position_m,mc_kg,bc_N_s_per_m,kc_N_per_m,x_c_m,x2_m,x3_m");
  std::size_t rows = 0;
  std::string last;
  while (std::getline(csv, line)) ++rows, last = line;
  EXPECT_EQ(rows, 2001u);
  EXPECT_EQ(last.substr(0, last.find(',')), "0.2");
}

TEST_F(Cli, RunAtRestWritesTheResultsKnownByHand) {
  // The mass–spring–damper ẍ = (u + d − c ẋ − k x)/m with its defaults (m = 1, c = 2, k = 100,
  // d = 0), started at x = 1 m, ẋ = 0 under the constant force u = 100 N: ẍ = (100 − 100)/1 = 0
  // exactly, so x stays 1 at every RK4 stage, and y = (x, ẋ) = (1, 0). Against the reference 0.75
  // (0 on the velocity channel) the error is 0.25 at every step: max |e| = RMS = 0.25, and the
  // output's mean 1, spread 0, min = max = 1.
  // The step 2⁻⁷ s over 0.5 s is 64 steps, recorded at k = 0, 8, …, 64: 9 rows, t = k/128, all
  // exact in binary and in the shortest decimal form.
  const fs::path f = dir_ / "rest.toml";
  std::ofstream(f) << "[study]\nname = \"rest\"\n\n[[run]]\nname = \"still\"\nt_end_s = 0.5\n"
                      "step_s = 0.0078125\ndecimation = 8\nreference = 0.75\n"
                      "plant = { type = \"mass_spring_damper\", x0_m = 1.0 }\n"
                      "controller = { type = \"passive\", u0 = 100.0 }\n"
                      "actuator = { type = \"ideal_gain\" }\n";
  const Result r = run_study(f);
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path out = dir_ / "out";
  std::stringstream csv;
  csv << std::ifstream(out / "still.csv").rdbuf();
  EXPECT_EQ(csv.str(),
            "t,reference_0,reference_1,y_measured_0,y_measured_1,y_0,y_1,command,actuator,"
            "plant_input\n"
            "0,0.75,0,1,0,1,0,100,100,100\n"
            "0.0625,0.75,0,1,0,1,0,100,100,100\n"
            "0.125,0.75,0,1,0,1,0,100,100,100\n"
            "0.1875,0.75,0,1,0,1,0,100,100,100\n"
            "0.25,0.75,0,1,0,1,0,100,100,100\n"
            "0.3125,0.75,0,1,0,1,0,100,100,100\n"
            "0.375,0.75,0,1,0,1,0,100,100,100\n"
            "0.4375,0.75,0,1,0,1,0,100,100,100\n"
            "0.5,0.75,0,1,0,1,0,100,100,100\n");
  const auto j = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& m = j["runs"][0]["metrics"];
  EXPECT_EQ(j["runs"][0]["status"], "ok");
  EXPECT_EQ(m["max_abs_error"], 0.25);
  EXPECT_EQ(m["rms_error"], 0.25);
  EXPECT_EQ(m["mean_output"], 1.0);
  EXPECT_EQ(m["std_output"], 0.0);
  EXPECT_EQ(m["min_output"], 1.0);
  EXPECT_EQ(m["max_output"], 1.0);
  // The command is the constant 100 N: RMS 100, no variation; every step k = 0 … 64 of the
  // 0.5 s window is a metrics sample.
  EXPECT_EQ(m["command_rms"], 100.0);
  EXPECT_EQ(m["command_tv_per_s"], 0.0);
  EXPECT_EQ(m["eval_samples"], 65.0);
  EXPECT_EQ(m["eval_duration_s"], 0.5);
}

TEST_F(Cli, TypoInAKeyIsRefusedWithASuggestion) {
  const Result r = run_study(study(std::string(kController) + "steper = \"rk4\"\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("s.toml:13:1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown key \"steper\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean \"stepper\""), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, AllowedKeysNameEachKeyOnce) {
  // With a source as the reference, `reference` is both a run key and a run setting: the list
  // of allowed keys names it once.
  const fs::path f = dir_ / "s.toml";
  std::ofstream(f) << "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nt_end_s = 0.1\n"
                   << "reference = { type = \"constant\", value = 1.0 }\nsteper = \"rk4\"\n"
                   << "plant = { type = \"mass_spring_damper\" }\n"
                   << "controller = { type = \"pi\" }\n";
  const Result r = run_study(f);
  EXPECT_EQ(r.code, 2);
  const std::size_t list = r.out.find("allowed keys: ");
  ASSERT_NE(list, std::string::npos) << r.out;
  const std::string keys = r.out.substr(list);
  const std::size_t first = keys.find(" reference,");
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_EQ(keys.find(" reference,", first + 1), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, AFloatWhereAnIntegerIsNeededIsCalledAFloat) {
  const std::string sweep =
      "\n[[sweep]]\nname = \"w\"\nbase = \"r\"\ndraws = 16.0\n"
      "random = { \"controller.V\" = { uniform = [2000.0, 4000.0] } }\n";
  const Result r = run_study(study(std::string(kController) + sweep));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("draws = 16 must be an integer in [1, 100000]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("16.0 is a float (an integer is written without a decimal point: 16)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, AReportShowsThePantographsUnitAndThePaperColumnOnlyWhereTheyApply) {
  // A mass-spring-damper study: no pantograph, and no run says what a paper reports.
  const fs::path f = dir_ / "s.toml";
  const std::string msd =
      "[study]\nname = \"s\"\n[defaults]\nt_end_s = 0.2\nreference = 0.01\n"
      "plant = { type = \"mass_spring_damper\" }\ncontroller = { type = \"pi\" }\n"
      "[[run]]\nname = \"a\"\n[[run]]\nname = \"b\"\n";
  std::ofstream(f) << msd;
  ASSERT_EQ(run_study(f).code, 0);
  const std::string report = vsclab_test::slurp(dir_ / "out" / "report.md");
  EXPECT_NE(report.find("units: [y] is the unit of the controlled output, see docs/metrics.md."),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("pantograph"), std::string::npos) << report;
  const auto header = lines_starting(report, "| run | status |");
  ASSERT_EQ(header.size(), 1u) << report;
  EXPECT_EQ(header[0].find("paper"), std::string::npos) << header[0];
  EXPECT_EQ(lines_starting(report, "| a | ok |")[0].back(), '|');
  // A run that cites a paper brings the column back, for every run.
  fs::remove_all(dir_ / "out");
  std::ofstream(f) << msd << "paper = \"±1 mm\"\n";
  ASSERT_EQ(run_study(f).code, 0);
  const std::string cited = vsclab_test::slurp(dir_ / "out" / "report.md");
  EXPECT_NE(lines_starting(cited, "| run | status |")[0].find(" paper |"), std::string::npos)
      << cited;
  EXPECT_NE(cited.find(" ±1 mm |\n"), std::string::npos) << cited;
}

TEST_F(Cli, TypoInAComponentParameter) {
  const Result r = run_study(study("controller = { type = \"vsc2\", V = 3000.0, betta = 0.9 }\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("betta"), std::string::npos);
  EXPECT_NE(r.out.find("did you mean \"beta\""), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, NegativeMassIsRefused) {
  const fs::path f = dir_ / "s.toml";
  std::ofstream(f) << "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nt_end_s = 0.1\n"
                      "[run.plant]\ntype = \"pantograph\"\nm2_kg = -7.6\n"
                   << "[run.controller]\ntype = \"passive\"\n";
  const Result r = run_study(f);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("s.toml:8:1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("m2_kg = -7.6 must be > 0 (kg)"), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, BetaOutOfRange) {
  const Result r = run_study(study("controller = { type = \"vsc2\", V = 3000.0, beta = 1.2 }\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("beta = 1.2 must be in (0.5, 1)"), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, UnknownControllerListsTheKnownOnes) {
  const Result r = run_study(study("controller = { type = \"vsc3\" }\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("unknown controller \"vsc3\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("known controllers: hgo_vsc, passive, pi, smc1, smc1_implicit, "
                       "super_twisting, super_twisting_implicit, vsc2"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("s.toml:12"), std::string::npos) << r.out;
  // The name may come from a plug-in: the message says how to load one.
  EXPECT_NE(r.out.find("plug-ins add components: [study] plugins = [\"libmine.so\"] or vsclab "
                       "--plugin FILE"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, MalformedTomlNamesTheLine) {
  const Result r = run_study(study(std::string(kController) + "decimation = = 3\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("s.toml:13:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("malformed TOML"), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, MissingFile) {
  const Result r = run("run " + (dir_ / "nope.toml").string() + " --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("nope.toml"), std::string::npos) << r.out;
}

TEST_F(Cli, InconsistentSettingsAreRefusedBeforeRunning) {
  // A controller period that is not a multiple of the step.
  Result r = run_study(study("controller = { type = \"vsc2\", sample_period_s = 1.5e-4 }\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("s.toml:12:31: run \"r\", controller (vsc2): sample_period_s = 0.00015 must "
                       "be a positive integer multiple of step_s = 0.0001 s"),
            std::string::npos)
      << r.out;
  // A negative period, refused by the controller slot's schema.
  r = run_study(study("controller = { type = \"vsc2\", sample_period_s = -1e-4 }\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("s.toml:12:31: run \"r\", controller (vsc2): sample_period_s = -0.0001 must "
                       "be >= 0 (s)"),
            std::string::npos)
      << r.out;
  // An evaluation window after the end of the run.
  r = run_study(study(std::string(kController) + "t_eval_start_s = 5.0\n"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("t_eval_start_s = 5"), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
}

TEST_F(Cli, SetOverridesAreValidatedLikeTheFile) {
  const fs::path f = study(kController);
  Result r = run_study(f, "--set r.controller.beta=0.4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--set r.controller.beta=0.4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("must be in (0.5, 1)"), std::string::npos) << r.out;
  r = run_study(f, "--set q.step_s=1e-3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("\"q\""), std::string::npos) << r.out;
  EXPECT_FALSE(output_left());
  r = run_study(f, "--set r.controller.V=2500 --set all.stepper=midpoint");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "out" / "summary.json"));
  EXPECT_EQ(j["runs"][0]["components"]["controller"]["params"]["V"], 2500.0);
  EXPECT_EQ(j["runs"][0]["settings"]["stepper"], "midpoint");
}

TEST_F(Cli, DivergingRunFailsWithExit1AndAFailedStatus) {
  // A PI with a huge negative gain makes the loop unstable; the state explodes.
  const fs::path f = dir_ / "s.toml";
  std::ofstream(f) << "[study]\nname = \"s\"\n[[run]]\nname = \"bad\"\nt_end_s = 5.0\nstep_s = "
                      "1e-3\nreference = 1.0\n"
                      "divergence_limit = 1e6\nplant = { type = \"mass_spring_damper\" }\n"
                      "controller = { type = \"pi\", kp = -1000.0, ki = 0.0 }\n"
                      "[[run]]\nname = \"good\"\nt_end_s = 1.0\nstep_s = 1e-3\nreference = 0.01\n"
                      "plant = { type = \"mass_spring_damper\" }\ncontroller = { type = \"pi\" }\n";
  const Result r = run_study(f);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("plant (mass_spring_damper) state"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(std::ifstream(dir_ / "out" / "summary.json"));
  EXPECT_EQ(j["runs"][0]["status"], "failed");
  EXPECT_NE(j["runs"][0]["reason"].get<std::string>().find("beyond divergence_limit"),
            std::string::npos);
  EXPECT_EQ(j["runs"][1]["status"], "ok");            // the other runs go on
  EXPECT_TRUE(fs::exists(dir_ / "out" / "bad.csv"));  // partial signals are kept
}

}  // namespace
