// `vsclab analyze` on other laws and loops: the super-twisting seen by σ, a relay whose command
// needs a bias (its asymmetric orbit), an orbit past the saturation, every kind of row in a
// short study, and the committed chattering study.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "analyze_test_support.h"
#include "cli_support.h"

namespace vsclab_test {
namespace {

namespace fs = std::filesystem;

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
  std::size_t clipped = 0;
  for (const char* method : {"harmonic_balance", "lprs", "sampled_orbits"})
    for (const auto& o : runs.at("smc1_mid")[method]) {
      EXPECT_TRUE(o["reaches_saturation"]) << method;
      ++clipped;
    }
  EXPECT_EQ(clipped, 3u) << "one prediction of each kind for smc1_mid";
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
}  // namespace vsclab_test
