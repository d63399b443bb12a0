// `vsclab analyze STUDY.toml`: the predicted chattering of a study's runs beside their
// simulated chattering (analysis.json, predictions.csv, analysis.md, <run>_W.csv), its figures
// scripts and data (figures/nyquist_<run>, figures/predicted_<sweep>; the tests pass
// --no-plots: no gnuplot), and bad input refused with exit code 2, a message naming
// file:line:col, and no files written.
// (the orbits of other laws and loops, and the committed study: test_analyze_orbits.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "analyze_test_support.h"
#include "cli_support.h"
#include "dat_support.h"

namespace vsclab_test {
namespace {

namespace fs = std::filesystem;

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
       "s.toml:20:8: [analysis]: runs: run \"pi\": pi acts on the measurement, not on sigma"},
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

TEST_F(Analyze, RunRefusesAnAnalysisTableNamingARunItCannotPredict) {
  // `vsclab run` writes the predictions into report.md: the same table mistake is refused there,
  // before anything runs. (The run was left out of the report, and the study exited 0.)
  const fs::path f = study(std::string(kStudy) + "\n[analysis]\nruns = [\"pi\"]\n");
  const auto r = cli("run " + f.string() + " --out " + out().string() + " -q --no-plots");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("s.toml:20:8: [analysis]: runs: run \"pi\": pi acts on the measurement"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out()));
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
}  // namespace vsclab_test
