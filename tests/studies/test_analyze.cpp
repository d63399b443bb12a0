// `vsclab analyze STUDY.toml`: the predicted chattering of a study's runs beside their
// simulated chattering (analysis.json, predictions.csv, analysis.md, <run>_W.csv), its figures
// scripts and data (figures/nyquist_<run>, figures/predicted_<sweep>; the tests pass
// --no-plots: no gnuplot), and bad input refused with exit code 2, a message naming
// file:line:col, and no files written.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "dat_support.h"

namespace {

namespace fs = std::filesystem;
using vsclab_test::slurp;

/// A relay → lag 0.1 s → m ẍ + 2 ẋ + 100 x = u (σ = x) study: the loop of
/// analysisPredictions.RelayThroughALagAndAResonance, and a PI run without a describing
/// function. `extra` is appended.
constexpr const char* kStudy = R"([study]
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
    dir_ = vsclab_test::scratch("analyze",
                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path study(const std::string& text) {
    const fs::path f = dir_ / "s.toml";
    std::ofstream(f) << text;
    return f;
  }
  vsclab_test::CliResult analyze(const fs::path& f) {
    return vsclab_test::cli("analyze " + f.string() + " --out " + out().string() +
                            " -q -j 2 --no-plots");
  }
  fs::path out() const { return dir_ / "out"; }
  /// Expects exit 2, `message` in the output and no output folder.
  void expect_refused(const fs::path& f, const std::string& message) {
    const auto r = analyze(f);
    EXPECT_EQ(r.code, 2) << slurp(f) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << slurp(f) << r.out;
    EXPECT_FALSE(fs::exists(out())) << slurp(f);
  }
  fs::path dir_;
};

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

TEST_F(Analyze, PredictionsBesideTheSimulation) {
  const auto r = analyze(study(std::string(kStudy) + "\n[analysis]\nbode_points = 50\n"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  EXPECT_EQ(j["study"], "relay_lag");
  ASSERT_EQ(j["runs"].size(), 2u);
  const auto& relay = j["runs"][0];
  EXPECT_EQ(relay["name"], "relay");
  EXPECT_EQ(relay["describing_function"], "relay");
  EXPECT_EQ(relay["linear_part"]["relative_degree"], 3);
  EXPECT_EQ(relay["linear_part"]["delay_s"], 5e-5);  // the hold of T = h: T/2
  // The LPRS against the run's own simulation: the tolerances of the core tests (1 %, 2 %).
  const auto& sim = relay["simulated"];
  ASSERT_TRUE(sim["ok"]);
  EXPECT_EQ(sim["t_from_s"], 10.0);
  ASSERT_EQ(relay["lprs"].size(), 1u);
  const auto& l = relay["lprs"][0];
  EXPECT_LT(rel(l["frequency_hz"], sim["sigma_frequency_hz"]), 0.01);
  EXPECT_LT(rel(l["amplitude"]["sigma"], sim["sigma_amplitude"]), 0.02);
  ASSERT_EQ(relay["harmonic_balance"].size(), 1u);
  const auto& hb = relay["harmonic_balance"][0];
  EXPECT_TRUE(hb["stable"]);
  EXPECT_TRUE(hb["filtering_passes"]);
  EXPECT_LT(rel(hb["frequency_hz"], sim["sigma_frequency_hz"]), 0.10);
  // The chattering at 1.74 Hz is below chatter_min_hz = 5 Hz: the summary metric sees another
  // line, and the table shows both frequencies.
  EXPECT_GT(sim["chatter_frequency_hz"].get<double>(), 5.0);
  EXPECT_EQ(j["runs"][1]["skipped"], "pi acts on the measurement, not on sigma");
  const std::string md = slurp(out() / "analysis.md");
  EXPECT_NE(md.find("| relay | smc1 | LPRS, reached | 1.742 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Loeb: stable | filtering 0.013 passes"), std::string::npos) << md;
  // The LPRS orbit's stability from its Poincaré map (tested against finite differences of the
  // simulated map in analysisPoincare): stable, beside Loeb's verdict.
  EXPECT_LT(l["spectral_radius"].get<double>(), 1.0);
  EXPECT_TRUE(l["orbitally_stable"]);
  EXPECT_NE(md.find(": stable; Loeb: stable | exact for the relay"), std::string::npos) << md;
  EXPECT_EQ(relay["dropped"].size(), 0u);
  EXPECT_NE(md.find("- `pi` (pi): pi acts on the measurement, not on sigma"), std::string::npos);
  const std::string csv = slurp(out() / "predictions.csv");
  EXPECT_NE(csv.find("\nrelay,smc1,harmonic_balance,0,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nrelay,smc1,lprs,0,0,"), std::string::npos) << csv;
  // W(jω) on 50 points: a header and 50 rows.
  const std::string w = slurp(out() / "relay_W.csv");
  EXPECT_EQ(std::count(w.begin(), w.end(), '\n'), 51) << w.substr(0, 200);
  EXPECT_EQ(w.rfind("omega_rad_s,magnitude,magnitude_db,phase_deg,real,imag\n", 0), 0u);
  EXPECT_FALSE(fs::exists(out() / "pi_W.csv"));
}

using vsclab_test::dat_block;

TEST_F(Analyze, FiguresNyquistAndPredictedAgainstSimulated) {
  std::string text = kStudy;
  text += R"(
[[sweep]]
name = "lag"
base = "relay"
signals = false
grid = { "filter1.tau_s" = [0.05, 0.2] }
)";
  const auto r = analyze(study(text));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  const fs::path fig = out() / "figures";
  // A Nyquist figure for the named run with a describing function only (not pi, not the
  // sweep's cases), and no PNG with --no-plots.
  EXPECT_TRUE(fs::exists(fig / "nyquist_relay.gp"));
  EXPECT_FALSE(fs::exists(fig / "nyquist_pi.dat"));
  EXPECT_FALSE(fs::exists(fig / "nyquist_lag_000.dat"));
  EXPECT_FALSE(fs::exists(fig / "nyquist_relay.png"));
  const std::string gp = slurp(fig / "nyquist_relay.gp");
  EXPECT_NE(gp.find("set output 'figures/nyquist_relay.png'"), std::string::npos) << gp;
  // Blocks: W(jω), the relay's locus −1/N(a) = −πa/(4K) (K = 1: the negative real axis), the
  // harmonic-balance solution, W(jΩ) at the LPRS frequency.
  const std::string nyq = slurp(fig / "nyquist_relay.dat");
  const auto locus = dat_block(nyq, 1);
  ASSERT_FALSE(locus.empty()) << nyq.substr(0, 300);
  for (const auto& row : locus) {
    const double a = std::stod(row[0]);
    EXPECT_NEAR(std::stod(row[1]), -std::numbers::pi * a / 4.0, 1e-12 * a) << a;
    EXPECT_EQ(std::stod(row[2]), 0.0) << a;
  }
  // The solution sits on the locus at its amplitude: W(jω) = −1/N(a) there.
  const auto& hb = j["runs"][0]["harmonic_balance"][0];
  const auto sol = dat_block(nyq, 2);
  ASSERT_EQ(sol.size(), 1u);
  const double a = hb["amplitude"]["sigma"];
  EXPECT_LT(rel(std::stod(sol[0][0]), -std::numbers::pi * a / 4.0), 1e-4) << sol[0][0];
  EXPECT_LT(std::fabs(std::stod(sol[0][1])), 1e-4 * a);
  EXPECT_EQ(dat_block(nyq, 3).size(), 1u);  // the LPRS point
  // Predicted against simulated: the base (τ = 0.1 s) and its two cases, sorted by τ, with the
  // values of analysis.json.
  EXPECT_TRUE(fs::exists(fig / "predicted_lag.gp"));
  const auto pts = dat_block(slurp(fig / "predicted_lag.dat"), 0);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_EQ(std::stod(pts[0][0]), 0.05);
  EXPECT_EQ(std::stod(pts[1][0]), 0.1);
  EXPECT_EQ(std::stod(pts[2][0]), 0.2);
  const auto& relay = j["runs"][0];
  EXPECT_EQ(std::stod(pts[1][1]), relay["harmonic_balance"][0]["frequency_hz"].get<double>());
  EXPECT_EQ(std::stod(pts[1][2]), relay["lprs"][0]["frequency_hz"].get<double>());
  EXPECT_EQ(std::stod(pts[1][3]), relay["simulated"]["sigma_frequency_hz"].get<double>());
  EXPECT_EQ(std::stod(pts[1][4]), relay["harmonic_balance"][0]["amplitude"]["sigma"].get<double>());
  EXPECT_EQ(std::stod(pts[1][6]), relay["simulated"]["sigma_amplitude"].get<double>());
  EXPECT_EQ(pts[1][7], "1");  // the check passes, stable, within the (absent) saturation
  EXPECT_FALSE(fs::exists(fig / "predicted_lag.png"));
}

TEST_F(Analyze, BadAnalysisTableRefusedAtItsKey) {
  struct Bad {
    std::string table, message;
  };
  const Bad cases[] = {
      {"[analysis]\nomega_max = 3.0\n",
       "s.toml:20:1: [analysis]: unknown key \"omega_max\"; allowed keys: runs, sweeps, "
       "omega_min_rad_s, omega_max_rad_s"},
      {"[analysis]\nruns = [\"relai\"]\n",
       "s.toml:20:8: [analysis]: runs: \"relai\" is not a run of the study (did you mean "
       "\"relay\"?)"},
      {"[analysis]\nruns = [\"pi\"]\n",
       "s.toml:19:1: [analysis]: run \"pi\": pi acts on the measurement, not on sigma"},
      {"[analysis]\nsweeps = [\"gains\"]\n",
       "s.toml:20:10: [analysis]: sweeps: \"gains\" is not a sweep of the study"},
      {"[analysis]\nomega_min_rad_s = 10.0\nomega_max_rad_s = 1.0\n",
       "s.toml:20:19: [analysis]: omega_min_rad_s = 10 must be below omega_max_rad_s = 1"},
      {"[analysis]\npoints = 20.5\n", "s.toml:20:10: [analysis]: points = 20.5 must be a whole"},
      {"[analysis]\nsampled_orbits = 1\n",
       "s.toml:20:18: [analysis]: sampled_orbits = 1 must be true or false"},
  };
  for (const Bad& b : cases) expect_refused(study(std::string(kStudy) + "\n" + b.table), b.message);
}

TEST_F(Analyze, AnalysisKeysSetFromTheCommandLine) {
  // --set analysis.KEY=VALUE replaces a key of [analysis] (or adds one); a bad one is refused
  // naming the option, before anything is written.
  const fs::path f = study(std::string(kStudy) + "\n[analysis]\nbode_points = 50\n");
  struct Bad {
    std::string set, message;
  };
  const Bad cases[] = {
      {"analysis.points=20.5",
       "--set analysis.points=20.5: [analysis]: points = 20.5 must be a "
       "whole number"},
      {"analysis.omega_max=3",
       "--set analysis.omega_max=3: [analysis]: unknown key "
       "\"omega_max\"; allowed keys: runs, sweeps,"},
      {"analysis.runs=[\"relai\"]",
       "--set analysis.runs=[\"relai\"]: [analysis]: runs: "
       "\"relai\" is not a run of the study"},
  };
  for (const Bad& b : cases) {
    const auto r = vsclab_test::cli("analyze " + f.string() + " --out " + out().string() +
                                    " -q --no-plots --set '" + b.set + "'");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(b.message), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out()));
  }
  const auto r =
      vsclab_test::cli("analyze " + f.string() + " --out " + out().string() +
                       " -q --no-plots --set analysis.bode_points=0 --set "
                       "'analysis.runs=[\"relay\"]' --set analysis.sampled_orbits=false");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(fs::exists(out() / "relay_W.csv"));  // bode_points = 50 replaced by 0
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  ASSERT_EQ(j["runs"].size(), 1u);  // pi not named: not listed
  EXPECT_TRUE(j["runs"][0]["sampled_orbits"].empty());
}

TEST_F(Analyze, RunReportCarriesThePredictionsOfAStudyWithAnalysis) {
  // `vsclab run` of a study with [analysis]: its report lists the predicted orbits (the LPRS
  // of the relay at 1.742 Hz, stable by rho); without [analysis] it has no such section.
  for (const bool with : {true, false}) {
    const fs::path f = study(std::string(kStudy) + (with ? "\n[analysis]\nbode_points = 0\n" : ""));
    const fs::path o = dir_ / (with ? "run_with" : "run_without");
    const auto r =
        vsclab_test::cli("run " + f.string() + " --out " + o.string() + " -q --no-plots");
    ASSERT_EQ(r.code, 0) << r.out;
    const std::string md = slurp(o / "report.md");
    EXPECT_EQ(md.find("## Predicted chattering") != std::string::npos, with) << md;
    EXPECT_EQ(
        md.find("| relay | smc1 | LPRS | 1.742 | 0.02907 | rho = 0.761330") != std::string::npos,
        with)
        << md;
  }
}

TEST_F(Analyze, NothingToAnalyse) {
  // Only a law on the measurement.
  const std::string text = R"([study]
name = "only_pi"

[[run]]
name = "pi"
t_end_s = 0.1
plant = { type = "mass_spring_damper" }
controller = { type = "pi" }
)";
  expect_refused(study(text),
                 "s.toml: no run of study \"only_pi\" has a controller with a describing "
                 "function");
}

TEST_F(Analyze, NoLinearPartAtTheOperatingPointRefusedAtTheBlock) {
  // The pantograph frozen at rest: the contact is open (λ = 0) where the loop is linearised.
  const std::string open_contact = R"([study]
name = "open"

[[run]]
name = "rest"
t_end_s = 0.1
reference = 100.0
plant = { type = "pantograph", v_max_m_s = 0.0, initial_state = "rest" }
controller = { type = "smc1", K = 200.0, u0 = -40.0 }
saturation = { upper = 0.0 }
)";
  expect_refused(study(open_contact),
                 "s.toml:8:9: run \"rest\": the chattering analysis: plant (pantograph): the "
                 "contact is open at the operating point");
  // A saturation active at the operating point: the command u0 = 5 outside [−1, 1].
  const std::string saturated = R"([study]
name = "saturated"

[[run]]
name = "sat"
t_end_s = 0.1
plant = { type = "mass_spring_damper" }
controller = { type = "smc1", K = 1.0, u0 = 5.0 }
saturation = { lower = -1.0, upper = 1.0 }
)";
  expect_refused(study(saturated),
                 "s.toml:9:14: run \"sat\": the chattering analysis: the saturation is active at "
                 "the operating point");
}

}  // namespace

namespace {

TEST_F(Analyze, SuperTwistingOnAMassSpringDamperSeenBySigma) {
  // Super-twisting on m ẍ + 2 ẋ + 100 x = u, σ = e = x: a limit cycle at 1.76 Hz. The error's
  // line above chatter_min_hz = 5 Hz is its 3rd harmonic; σ's own (from 0 Hz) is the cycle.
  const auto r = analyze(study(R"([study]
name = "st_msd"

[defaults]
t_end_s = 10.0
step_s = 1e-4
t_eval_start_s = 5.0
plant = { type = "mass_spring_damper", x0_m = 0.01 }

[[run]]
name = "st"
controller = { type = "super_twisting", C = 10.0, u0 = 0.0 }

[analysis]
bode_points = 0
)"));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  const auto& sim = j["runs"][0]["simulated"];
  ASSERT_GE(sim["sigma_crossings"].get<int>(), 5);
  const double crossings = sim["sigma_frequency_hz"], line = sim["sigma_line_hz"];
  EXPECT_LT(rel(line, crossings), 0.10);
  EXPECT_GT(rel(sim["chatter_frequency_hz"], crossings), 1.0);  // the metric of e: not σ's cycle
  // The table compares the prediction with σ's crossings and shows σ's line beside them.
  const std::string md = slurp(out() / "analysis.md");
  EXPECT_NE(md.find("| st | super_twisting | harmonic balance, reached | "), std::string::npos)
      << md;
  EXPECT_EQ(md.find("chatter_frequency_hz |"), std::string::npos) << md;
}

TEST_F(Analyze, ARelayWhoseCommandNeedsABiasGetsItsAsymmetricOrbit) {
  // The relay study held at x = r = 0.1 m needs k r = 10 N: with u0 = 0 the relay (K = 12)
  // chatters about 10 N. The symmetric predictions are flagged (the symmetric LPRS is 2.6 % off in
  // amplitude); the exact asymmetric orbit (asymmetric_relay.h) is within 1 % and 2 % of the
  // run, as the LPRS is for the centred relay (u0 = 10).
  std::string text = kStudy;
  text.replace(text.find("t_eval_start_s"), 0, "reference = 0.1\n");
  text.replace(text.find("K = 1.0, phi = 0.0, u0 = 0.0"), 28, "K = 12.0, phi = 0.0, u0 = 0.0");
  text += R"(
[[run]]
name = "relay_u0"
controller = { type = "smc1", K = 12.0, phi = 0.0, u0 = 10.0 }

[analysis]
runs = ["relay", "relay_u0"]
bode_points = 0
)";
  const auto r = analyze(study(text));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  const auto& biased = j["runs"][0];
  EXPECT_NEAR(biased["linear_part"]["command_bias"].get<double>(), 10.0, 1e-6);
  ASSERT_EQ(biased["lprs"].size(), 1u);
  EXPECT_TRUE(biased["lprs"][0]["asymmetric"]);
  const auto& orbit = biased["lprs"][0]["asymmetric_orbit"];
  ASSERT_FALSE(orbit.is_null());
  const auto& bsim = biased["simulated"];
  EXPECT_LT(rel(orbit["frequency_hz"], bsim["sigma_frequency_hz"]), 0.01);
  EXPECT_LT(rel(orbit["sigma_amplitude"], bsim["sigma_amplitude"]), 0.02);
  EXPECT_GT(rel(biased["lprs"][0]["amplitude"]["sigma"], bsim["sigma_amplitude"]), 0.02);
  const auto& centred = j["runs"][1];
  EXPECT_NEAR(centred["linear_part"]["command_bias"].get<double>(), 0.0, 1e-6);
  ASSERT_EQ(centred["lprs"].size(), 1u);
  EXPECT_FALSE(centred["lprs"][0]["asymmetric"]);
  const auto& sim = centred["simulated"];
  EXPECT_LT(rel(centred["lprs"][0]["frequency_hz"], sim["sigma_frequency_hz"]), 0.01);
  EXPECT_LT(rel(centred["lprs"][0]["amplitude"]["sigma"], sim["sigma_amplitude"]), 0.02);
  // The LPRS row is the asymmetric orbit's; the harmonic balance's is flagged, never exact.
  const std::string md = slurp(out() / "analysis.md");
  EXPECT_NE(md.find("| relay | smc1 | LPRS, asymmetric, reached |"), std::string::npos) << md;
  const std::size_t hb = md.find("| relay | smc1 | harmonic balance");
  ASSERT_NE(hb, std::string::npos) << md;
  const std::string hb_row = md.substr(hb, md.find('\n', hb) - hb);
  EXPECT_NE(hb_row.find("asymmetric (command bias 10 against the relay level 12): the symmetric "
                        "prediction does not apply"),
            std::string::npos)
      << hb_row;
  EXPECT_EQ(hb_row.find("exact"), std::string::npos) << hb_row;
  // The asymmetric orbit's own stability (its period's Poincaré map), in the JSON and the row;
  // its value is tested against the simulated map in analysisPoincare.
  EXPECT_TRUE(orbit["orbitally_stable"]);
  EXPECT_LT(orbit["spectral_radius"].get<double>(), 1.0);
  const std::size_t lp = md.find("| relay | smc1 | LPRS, asymmetric");
  const std::string lprs_row = md.substr(lp, md.find('\n', lp) - lp);
  EXPECT_NE(lprs_row.find(fmt::format("rho = {:.6f}", orbit["spectral_radius"].get<double>())),
            std::string::npos)
      << lprs_row;
  EXPECT_EQ(lprs_row.find("not computed"), std::string::npos) << lprs_row;
}

TEST_F(Analyze, AnOrbitPastTheSaturationIsMarked) {
  // The relay study with the plant input limited to ±0.5: the predicted orbit's plant input
  // (0.86 for the harmonic balance, 0.89 for the LPRS) would swing past it.
  std::string text = kStudy;
  text += "\n[analysis]\nruns = [\"relay\"]\nbode_points = 0\n";
  text.replace(text.find("filters = ["), 0, "saturation = { lower = -0.5, upper = 0.5 }\n");
  const auto r = analyze(study(text));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  ASSERT_EQ(j["runs"].size(), 1u);  // pi not named: not listed
  const auto& relay = j["runs"][0];
  // The orbit's centre is the input 0 that holds x = r = 0: 0.5 from either bound (to the
  // rounding of the least-squares solve).
  EXPECT_NEAR(relay["linear_part"]["saturation_margin"].get<double>(), 0.5, 1e-9);
  EXPECT_TRUE(relay["harmonic_balance"][0]["reaches_saturation"]);
  EXPECT_TRUE(relay["lprs"][0]["reaches_saturation"]);
  EXPECT_NE(slurp(out() / "analysis.md").find("reaches the saturation: not this orbit"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out() / "relay_W.csv"));  // bode_points = 0
}

}  // namespace

namespace {

/// A short study with each kind of row the whole chattering study has: kept sampled orbits, a
/// dropped degenerate orbit listed with its reason, and the cases of a sweep over an actuator key.
TEST_F(Analyze, EveryKindOfRowInAShortStudy) {
  const auto r = analyze(fs::path(VSCLAB_SOURCE_DIR) / "tests" / "studies" / "data" /
                         "analysis_features.toml");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  std::map<std::string, nlohmann::json> runs;
  for (const auto& run : j["runs"]) runs[run["name"]] = run;
  ASSERT_EQ(runs.size(), 5u);
  for (const char* name : {"smc1_mid", "vsc2_mid", "omega_n_000"}) {
    ASSERT_FALSE(runs.at(name)["sampled_orbits"].empty()) << name;
    for (const auto& o : runs.at(name)["sampled_orbits"]) {
      EXPECT_GT(o["amplitude"]["sigma"].get<double>(), 0.0) << name;
      EXPECT_GE(o["half_period_samples"].get<int>(), 2) << name;
    }
  }
  const auto& dropped = runs.at("vsc2_prefilter_slow_actuator")["dropped"];
  ASSERT_EQ(dropped.size(), 1u) << dropped.dump();
  EXPECT_EQ(dropped[0]["method"], "sampled_orbit");
  EXPECT_EQ(dropped[0]["half_period_samples"], 1);
  EXPECT_LT(dropped[0]["sigma_amplitude"].get<double>(), 1e-9);
  EXPECT_EQ(dropped[0]["reason"].get<std::string>().rfind("degenerate", 0), 0u);
  const std::string md = slurp(out() / "analysis.md");
  const auto at = md.find("Found but not predictions");
  ASSERT_NE(at, std::string::npos) << md;
  EXPECT_NE(md.find("- `vsc2_prefilter_slow_actuator` (vsc2): sampled_orbit at ", at),
            std::string::npos)
      << md.substr(at);
  // The 2-VSC commands the wire force's rate: W has the integrator, ρ(Φ) is 1 up to rounding,
  // and its sampled orbits are neutral, never "stable" by the rounding of ρ; the relay's decay.
  for (const auto& o : runs.at("vsc2_mid")["sampled_orbits"])
    EXPECT_NEAR(o["spectral_radius"].get<double>(), 1.0, 1e-12);
  for (const auto& o : runs.at("smc1_mid")["sampled_orbits"])
    EXPECT_LT(o["spectral_radius"].get<double>(), 1.0 - 1e-6);
  std::istringstream csv(slurp(out() / "predictions.csv"));
  std::string line;
  std::map<std::string, std::set<std::string>> stable_of;  // run → its sampled orbits' `stable`
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    if (f.size() > 8 && f[2] == "sampled_orbit") stable_of[f[0]].insert(f[8]);
  }
  EXPECT_EQ(stable_of["vsc2_mid"], std::set<std::string>{"0"});
  EXPECT_EQ(stable_of["smc1_mid"], std::set<std::string>{"1"});
  EXPECT_NE(md.find("(neutral: W has a pole on the imaginary axis)"), std::string::npos);
}

/// The committed study: it analyses, and its headline rows hold (docs/chattering.md §10). Its own
/// suite: CI's sanitizer stage leaves it out, as it leaves out the other full studies' numbers
/// (docs/development.md, "What the sanitizer stage leaves out").
class AnalyzeChatteringStudy : public Analyze {};

TEST_F(AnalyzeChatteringStudy, TheChatteringStudy) {
  const fs::path f = fs::path(VSCLAB_SOURCE_DIR) / "studies" / "chattering.toml";
  const auto r = analyze(f);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out() / "analysis.json"));
  std::map<std::string, nlohmann::json> runs;
  for (const auto& run : j["runs"]) runs[run["name"]] = run;
  ASSERT_EQ(runs.size(), 47u);
  // Only real predictions: every kept orbit has a positive σ amplitude and at least 4 samples
  // per period; the 2-VSC's pattern alternating every sample (8e-12 N, N = 1) is dropped.
  for (const auto& [name, run] : runs) {
    const double T = run["linear_part"]["sample_period_s"];
    for (const char* method : {"harmonic_balance", "lprs", "sampled_orbits"})
      for (const auto& o : run[method]) {
        EXPECT_GT(o["amplitude"]["sigma"].get<double>(), 0.0) << name << " " << method;
        EXPECT_GE(1.0 / (o["frequency_hz"].get<double>() * T), 4.0) << name << " " << method;
      }
  }
  int degenerate = 0;
  for (const auto& d : runs.at("omega_n_012")["dropped"])
    if (d["method"] == "sampled_orbit" && d["half_period_samples"] == 1) {
      EXPECT_LT(d["sigma_amplitude"].get<double>(), 1e-9);
      EXPECT_EQ(d["reason"].get<std::string>().rfind("degenerate", 0), 0u) << d["reason"];
      ++degenerate;
    }
  EXPECT_EQ(degenerate, 1);
  // Test 2's chain frozen at mid-span: the solution whose filtering check passes is the orbit.
  const auto& t2 = runs.at("vsc2_mid_prefilter");
  const double f_sim = t2["simulated"]["sigma_frequency_hz"],
               a_sim = t2["simulated"]["sigma_amplitude"];
  int passing = 0;
  for (const auto& o : t2["harmonic_balance"]) {
    if (!o["filtering_passes"]) continue;
    ++passing;
    EXPECT_LT(rel(o["frequency_hz"], f_sim), 0.10);
    EXPECT_LT(rel(o["amplitude"]["sigma"], a_sim), 0.25);
  }
  EXPECT_EQ(passing, 1);
  // The relay without the pre-filter: clipped by f_c <= 0, every prediction says so.
  for (const char* method : {"harmonic_balance", "lprs", "sampled_orbits"})
    for (const auto& o : runs.at("smc1_mid")[method])
      EXPECT_TRUE(o["reaches_saturation"]) << method;
  // The textbook relay: its orbit is neutrally stable (the double integrator) and its amplitude
  // wanders; half σ's peak-to-peak over the window is the envelope's largest, 29 % above the
  // LPRS, while the median period's amplitude is within 2 % of it (docs/chattering.md §10b).
  const auto& sgn = runs.at("sgn_textbook");
  ASSERT_EQ(sgn["lprs"].size(), 1u);
  const double a_lprs = sgn["lprs"][0]["amplitude"]["sigma"];
  EXPECT_LT(rel(a_lprs, sgn["simulated"]["sigma_median_period_amplitude"]), 0.02);
  EXPECT_GT(rel(a_lprs, sgn["simulated"]["sigma_amplitude"]), 0.2);
  // With the pre-filter the LPRS is within its tolerances of the simulated relay.
  const auto& pf = runs.at("smc1_mid_prefilter");
  ASSERT_EQ(pf["lprs"].size(), 1u);
  EXPECT_FALSE(pf["lprs"][0]["reaches_saturation"]);
  EXPECT_LT(rel(pf["lprs"][0]["frequency_hz"], pf["simulated"]["sigma_frequency_hz"]), 0.01);
  EXPECT_LT(rel(pf["lprs"][0]["amplitude"]["sigma"], pf["simulated"]["sigma_amplitude"]), 0.02);
}

}  // namespace
