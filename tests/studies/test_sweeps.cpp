// Sweeps: Monte-Carlo draws (reproducible, in range, shared by groups and across bases), the case
// layout, filter keys and --set on a base run, and bad sweep tables (running sweeps:
// test_sweep_runs.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cli_support.h"
#include "sweep_test_support.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"
#include "vsclab/studies/sweep_random.h"

namespace vsclab_test {
namespace {

namespace fs = std::filesystem;
using namespace vsclab;

/// Replaces the first `from` in `text` by `to` (a test failure if `from` is not there).
void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// ---------------------------------------------------------------------------------------------
TEST(SweepRandom, DrawsAreReproducibleAndFollowTheirDistribution) {
  RandomParam k{"plant.kc0_N_per_m", "uniform_rel", "", 0.2, 0.0, 7000.0};
  double sum = 0.0, lo = 1e300, hi = -1e300;
  const int n = 20000;
  for (int d = 0; d < n; ++d) {
    const double v = draw_random(k, 3, "s", static_cast<std::uint64_t>(d));
    EXPECT_EQ(
        v, draw_random(k, 3, "s", static_cast<std::uint64_t>(d)));  // a pure function of its inputs
    sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
  }
  EXPECT_GE(lo, 5600.0);
  EXPECT_LE(hi, 8400.0);
  EXPECT_LT(lo, 5620.0);  // the whole interval is reached
  EXPECT_GT(hi, 8380.0);
  EXPECT_NEAR(sum / n, 7000.0, 7000.0 * 0.2 * 0.03);  // 0.58 sd/√n ≈ 0.004 of the half-width

  RandomParam g{"x", "normal", "", 5.0, 2.0, 0.0};
  double s1 = 0.0, s2 = 0.0;
  for (int d = 0; d < n; ++d) {
    const double v = draw_random(g, 3, "s", static_cast<std::uint64_t>(d));
    s1 += v, s2 += v * v;
  }
  const double mean = s1 / n, sd = std::sqrt(s2 / n - mean * mean);
  EXPECT_NEAR(mean, 5.0, 0.05);
  EXPECT_NEAR(sd, 2.0, 0.05);

  RandomParam die{"sensor.seed", "integers", "", 1.0, 6.0, 0.0};
  std::map<double, int> faces;
  for (int d = 0; d < 6000; ++d) ++faces[draw_random(die, 3, "s", static_cast<std::uint64_t>(d))];
  ASSERT_EQ(faces.size(), 6u);
  for (const auto& [v, c] : faces) {
    EXPECT_EQ(v, std::floor(v));
    EXPECT_GE(v, 1.0);
    EXPECT_LE(v, 6.0);
    EXPECT_NEAR(c, 1000, 150) << "face " << v;
  }

  // Keys of one group share the variate; other groups, sweeps and seeds do not.
  RandomParam k1{"plant.kc1_N_per_m", "uniform_rel", "stiffness", 0.2, 0.0, 3360.0};
  RandomParam k0{"plant.kc0_N_per_m", "uniform_rel", "stiffness", 0.2, 0.0, 7000.0};
  RandomParam m0{"plant.mc0_kg", "uniform_rel", "", 0.2, 0.0, 7000.0};
  for (std::uint64_t d = 0; d < 50; ++d) {
    EXPECT_DOUBLE_EQ(draw_random(k0, 3, "s", d) / 7000.0, draw_random(k1, 3, "s", d) / 3360.0);
    EXPECT_NE(draw_random(k0, 3, "s", d), draw_random(m0, 3, "s", d));
    EXPECT_NE(draw_random(k0, 3, "s", d), draw_random(k0, 4, "s", d));
    EXPECT_NE(draw_random(k0, 3, "s", d), draw_random(k0, 3, "t", d));
  }
}

/// Φ and the standard normal density, for the moments of a truncated normal.
double phi(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }
double cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

TEST(SweepRandom, ATruncatedNormalStaysInItsBoundsWithTheMomentsOfItsFormula) {
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    RandomParam p;
    double m, s;  ///< the untruncated normal m + s z
  };
  RandomParam two_sided{"x", "normal", "", 1.0, 2.0, 0.0};
  two_sided.min = 0.0, two_sided.max = 4.0;
  RandomParam upper_tail{"x", "normal", "", 0.0, 1.0, 0.0};  // the far tail: z in [3, 3.5]
  upper_tail.min = 3.0, upper_tail.max = 3.5;
  RandomParam lower_tail{"x", "normal", "", 0.0, 1.0, 0.0};  // one-sided: z ≤ −2.5
  lower_tail.max = -2.5;
  RandomParam mass{"plant.mc0_kg", "normal_rel", "", 0.5, 0.0, 7.6};  // a mass never below 1 kg
  mass.min = 1.0;
  RandomParam negative{"x", "normal_rel", "", 0.3, 0.0, -10.0};  // s = base·a < 0
  negative.min = -12.0, negative.max = -9.0;
  const Case cases[] = {{two_sided, 1.0, 2.0},
                        {upper_tail, 0.0, 1.0},
                        {lower_tail, 0.0, 1.0},
                        {mass, 7.6, 7.6 * 0.5},
                        {negative, -10.0, 3.0}};
  const int n = 100000;
  for (const Case& k : cases) {
    SCOPED_TRACE(k.p.key + " " + k.p.dist + " in [" + std::to_string(k.p.min) + ", " +
                 std::to_string(k.p.max) + "]");
    EXPECT_EQ(truncation_problem(k.p), "");
    double s1 = 0.0, s2 = 0.0, lo = inf, hi = -inf;
    for (int d = 0; d < n; ++d) {
      const double v = draw_random(k.p, 3, "s", static_cast<std::uint64_t>(d));
      ASSERT_EQ(v, draw_random(k.p, 3, "s", static_cast<std::uint64_t>(d)));  // pure
      ASSERT_GE(v, k.p.min);
      ASSERT_LE(v, k.p.max);
      s1 += v, s2 += v * v, lo = std::min(lo, v), hi = std::max(hi, v);
    }
    // The moments of the normal m + s z truncated to z in [α, β], Z = Φ(β) − Φ(α):
    //   E = m + s (φ(α) − φ(β)) / Z,   Var = s² [1 + (α φ(α) − β φ(β)) / Z − ((φ(α) − φ(β)) / Z)²]
    const double a = std::min((k.p.min - k.m) / k.s, (k.p.max - k.m) / k.s);
    const double b = std::max((k.p.min - k.m) / k.s, (k.p.max - k.m) / k.s);
    const double z = cdf(b) - cdf(a), d = (phi(a) - phi(b)) / z;
    const double ta = std::isfinite(a) ? a * phi(a) : 0.0, tb = std::isfinite(b) ? b * phi(b) : 0.0;
    const double mean = k.m + std::fabs(k.s) * (k.s > 0 ? d : -d);
    const double var = k.s * k.s * (1.0 + (ta - tb) / z - d * d);
    const double got_mean = s1 / n, got_var = s2 / n - got_mean * got_mean;
    // Within 5 standard errors: sd/√n for the mean, and σ²·√(2/n) for the variance (a truncated
    // normal has a negative excess kurtosis, so its sample variance varies less than that).
    EXPECT_NEAR(got_mean, mean, 5.0 * std::sqrt(var / n));
    EXPECT_NEAR(got_var, var, 5.0 * var * std::sqrt(2.0 / n));
    // The whole range is reached: within 1 % of its width of each finite bound (or 3 σ).
    const double width =
        std::isfinite(k.p.max - k.p.min) ? k.p.max - k.p.min : 3.0 * std::fabs(k.s);
    if (std::isfinite(k.p.min)) {
      EXPECT_LT(lo, k.p.min + 0.01 * width);
    }
    if (std::isfinite(k.p.max)) {
      EXPECT_GT(hi, k.p.max - 0.01 * width);
    }
  }
  // The untruncated draw is unchanged (Box–Muller): setting no bound is not a truncation.
  RandomParam plain{"x", "normal", "", 1.0, 2.0, 0.0};
  EXPECT_FALSE(plain.truncated());
  RandomParam far{"x", "normal", "", 0.0, 1.0, 0.0};
  far.min = 50.0;
  EXPECT_NE(truncation_problem(far).find("it has no probability"), std::string::npos);
  RandomParam flat{"x", "normal", "", 5.0, 0.0, 0.0};
  flat.max = 4.0;
  EXPECT_NE(truncation_problem(flat).find("every draw is 5, outside [-inf, 4]"), std::string::npos)
      << truncation_problem(flat);
}

TEST(SweepLoad, AnUntruncatedDrawThatIsInvalidFailsNamingTheCaseAndMinKeepsItValid) {
  // mc0_kg ~ N(−100, 100²): most of the 5 draws are negative masses.
  std::string text = sweep_study();
  replace_once(text, "\"plant.mc0_kg\" = { uniform_rel = 0.2 }",
               "\"plant.mc0_kg\" = { normal = [-100.0, 100.0] }");
  try {
    load_mc(text);
    ADD_FAILURE() << "a negative mass was accepted";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("(sweep \"robust\", case "), std::string::npos) << m;
    EXPECT_NE(m.find("plant (pantograph): mc0_kg = -"), std::string::npos) << m;
    EXPECT_NE(m.find("must be > 0"), std::string::npos) << m;
  }
  // With min = 150 kg every draw is a valid catenary mass (mc0_kg > |mc1_kg| = 100 kg).
  replace_once(text, "normal = [-100.0, 100.0] }", "normal = [-100.0, 100.0], min = 150.0 }");
  const PreparedStudy ps = load_mc(text);
  const SweepConfig& sc = ps.study.sweeps[0];
  const std::size_t k = static_cast<std::size_t>(
      std::find(sc.keys.begin(), sc.keys.end(), "plant.mc0_kg") - sc.keys.begin());
  ASSERT_LT(k, sc.keys.size());
  for (std::size_t c = 0; c < sc.runs.size(); ++c)
    EXPECT_GE(std::stod(sc.values[c][k]), 150.0) << "case " << c;
  // The bounds are in the sweep's table and in the report.
  const fs::path d = sweep_scratch("truncated");
  run_study(ps, d, options(2));
  const auto j = nlohmann::json::parse(slurp(d / "sweep_robust.json"));
  bool found = false;
  for (const auto& r : j["random"])
    if (r["key"] == "plant.mc0_kg") {
      found = true;
      EXPECT_EQ(r["min"], 150.0);
      EXPECT_TRUE(r["max"].is_null());
    }
  EXPECT_TRUE(found);
  EXPECT_NE(slurp(d / "report.md")
                .find("- `plant.mc0_kg`: normal, mean -100, standard deviation 100, truncated to "
                      "≥ 150\n"),
            std::string::npos);
  fs::remove_all(d);
}

TEST(SweepLoad, CasesAreBasesTimesGridTimesDrawsWithCommonRandomNumbers) {
  const PreparedStudy ps = load_mc(sweep_study());
  ASSERT_EQ(ps.study.sweeps.size(), 1u);
  const SweepConfig& sc = ps.study.sweeps[0];
  ASSERT_EQ(sc.runs.size(), 2u * 3u * 5u);
  ASSERT_EQ(ps.study.runs.size(), 2u + 30u);
  ASSERT_EQ(sc.keys,
            (std::vector<std::string>{"plant.v_max_m_s", "plant.kc0_N_per_m", "plant.kc1_N_per_m",
                                      "plant.mc0_kg", "sensor.seed"}));
  EXPECT_EQ(sc.grid_keys, 1u);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const RunConfig& rc = ps.study.runs[sc.runs[c]];
    char name[32];
    std::snprintf(name, sizeof name, "robust_%03zu", c);
    EXPECT_EQ(rc.name, name);
    EXPECT_FALSE(rc.write_signals);
    EXPECT_EQ(sc.case_base[c], c / 15);  // c = (b·G + g)·D + d
    EXPECT_EQ(sc.case_draw[c], static_cast<std::int64_t>(c % 5));
    EXPECT_EQ(rc.controller.type, c < 15 ? "vsc2" : "smc1");
    EXPECT_EQ(std::get<double>(rc.plant.effective.at("v_max_m_s")),
              (std::vector<double>{30.0, 60.0, 90.0})[(c / 5) % 3]);
    // The case's plant has the drawn values, mean and harmonic scaled by one factor.
    const double kc0 = std::get<double>(rc.plant.effective.at("kc0_N_per_m"));
    const double kc1 = std::get<double>(rc.plant.effective.at("kc1_N_per_m"));
    EXPECT_DOUBLE_EQ(kc0 / 7000.0, kc1 / 3360.0);
    EXPECT_GE(kc0, 5600.0);
    EXPECT_LE(kc0, 8400.0);
    EXPECT_EQ(std::to_string(std::get<std::int64_t>(rc.sensor_config.effective.at("seed"))),
              sc.values[c][4]);
    // Common random numbers: draw d is the same catenary for every base and speed.
    const std::size_t same_draw_other_base = (c + 15) % 30, same_draw_other_speed = (c + 5) % 30;
    for (std::size_t k = 1; k < sc.keys.size(); ++k) {
      EXPECT_EQ(sc.values[c][k], sc.values[same_draw_other_base][k]);
      EXPECT_EQ(sc.values[c][k], sc.values[same_draw_other_speed][k]);
    }
  }
  EXPECT_NE(sc.values[0][1], sc.values[1][1]);  // different draws differ

  // Without common random numbers every case has its own stream; another seed, other values.
  const PreparedStudy independent = load_mc(sweep_study(0.3, "common_random_numbers = false\n"));
  const SweepConfig& si = independent.study.sweeps[0];
  EXPECT_EQ(si.values[0], sc.values[0]);  // case 0 is draw 0 either way
  EXPECT_NE(si.values[5][1], sc.values[5][1]);
  EXPECT_NE(si.values[15][1], sc.values[15][1]);
  std::string reseeded = sweep_study();
  reseeded.replace(reseeded.find("seed = 11"), 9, "seed = 12");
  EXPECT_NE(load_mc(reseeded).study.sweeps[0].values[0][1], sc.values[0][1]);
  // Loading twice gives the same cases.
  EXPECT_EQ(load_mc(sweep_study()).study.sweeps[0].values, sc.values);
}

TEST(SweepLoad, FilterKeysSetAParameterOfTheNthFilter) {
  std::string text = sweep_study();
  auto sub = [&](const std::string& from, const std::string& to) { replace_once(text, from, to); };
  sub("[sweep.grid]\n", "[sweep.grid]\n\"filter1.gain\" = [0.5, 2.0]\n");
  sub("\"plant.mc0_kg\" = { uniform_rel = 0.2 }",
      "\"filter1.initial_output\" = { uniform = [-1, 1] }");
  sub("bases = [\"vsc2\", \"smc1\"]", "base = \"vsc2\"");
  const PreparedStudy ps = load_mc(text);
  const SweepConfig& sc = ps.study.sweeps[0];
  ASSERT_EQ(sc.runs.size(), 2u * 3u * 5u);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const RunConfig& rc = ps.study.runs[sc.runs[c]];
    ASSERT_EQ(rc.filters.size(), 1u);
    EXPECT_EQ(rc.filters[0].type, "integrator");
    EXPECT_EQ(std::get<double>(rc.filters[0].effective.at("gain")), c < 15 ? 0.5 : 2.0);
    const double y0 = std::get<double>(rc.filters[0].effective.at("initial_output"));
    EXPECT_EQ(to_string(ParamValue(y0)), sc.values[c][2]);
    EXPECT_GE(y0, -1.0);
    EXPECT_LE(y0, 1.0);
    EXPECT_EQ(rc.controller.type, "vsc2");
  }
  sub("\"filter1.gain\"", "\"filter2.gain\"");
  try {
    load_mc(text);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("key \"filter2.gain\": base run \"vsc2\" has 1 filter(s)"),
              std::string::npos)
        << e.what();
  }
}

TEST(SweepLoad, AFilterKeyKeepsTheFiltersOtherParametersAndTheOtherFilters) {
  std::string text = sweep_study();
  auto sub = [&](const std::string& from, const std::string& to) { replace_once(text, from, to); };
  sub("filters = [{ type = \"integrator\" }]",
      "filters = [{ type = \"first_order_lag\", tau_s = 0.02, gain = 1.5, initial_output = 0.25 }, "
      "{ type = \"transfer_function\", numerator = [2.0], denominator = [0.01, 1.0] }]");
  sub("[sweep.grid]\n", "[sweep.grid]\n\"filter1.tau_s\" = [0.01, 0.03]\n");
  sub("bases = [\"vsc2\", \"smc1\"]", "base = \"vsc2\"");
  const PreparedStudy ps = load_mc(text);
  const SweepConfig& sc = ps.study.sweeps[0];
  ASSERT_EQ(sc.runs.size(), 2u * 3u * 5u);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const RunConfig& rc = ps.study.runs[sc.runs[c]];
    ASSERT_EQ(rc.filters.size(), 2u);
    const ComponentConfig& lag = rc.filters[0];
    EXPECT_EQ(lag.type, "first_order_lag");
    EXPECT_EQ(std::get<double>(lag.params.at("tau_s")), c < 15 ? 0.01 : 0.03);
    EXPECT_EQ(std::get<double>(lag.params.at("gain")), 1.5);
    EXPECT_EQ(std::get<double>(lag.params.at("initial_output")), 0.25);
    const ComponentConfig& tf = rc.filters[1];
    EXPECT_EQ(tf.type, "transfer_function");
    EXPECT_EQ(std::get<std::vector<double>>(tf.params.at("numerator")), std::vector<double>{2.0});
    EXPECT_EQ(std::get<std::vector<double>>(tf.params.at("denominator")),
              (std::vector<double>{0.01, 1.0}));
  }
}

TEST(SweepLoad, SetOnABaseRunReachesItsCases) {
  const PreparedStudy ps =
      load_mc(sweep_study(), {"vsc2.controller.V=700", "smc1.plant.kc0_N_per_m=8000"});
  const SweepConfig& sc = ps.study.sweeps[0];
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const RunConfig& rc = ps.study.runs[sc.runs[c]];
    if (sc.case_base[c] == 0) {
      EXPECT_EQ(std::get<double>(rc.controller.effective.at("V")), 700.0) << rc.name;
      const double kc0 = std::get<double>(rc.plant.effective.at("kc0_N_per_m"));
      EXPECT_TRUE(kc0 >= 5600.0 && kc0 <= 8400.0) << kc0;
    } else {
      const double kc0 =
          std::get<double>(rc.plant.effective.at("kc0_N_per_m"));  // drawn around the base's 8000
      EXPECT_TRUE(kc0 >= 6400.0 && kc0 <= 9600.0) << kc0;
      EXPECT_DOUBLE_EQ(
          kc0 / 8000.0,
          std::get<double>(ps.study.runs[sc.runs[c - 15]].plant.effective.at("kc0_N_per_m")) /
              7000.0);
    }
  }
}

struct BadSweep {
  const char* name;
  const char* from;  ///< replaced in sweep_study() by `to`
  const char* to;
  const char* expect;
  const char* key;  ///< where the message says the mistake is: the table and the key
};

class BadSweeps : public ::testing::TestWithParam<BadSweep> {};

TEST_P(BadSweeps, RefusedWithAMessageNamingTheKey) {
  const BadSweep& b = GetParam();
  std::string text = sweep_study();
  const auto at = text.find(b.from);
  ASSERT_NE(at, std::string::npos) << b.from;
  text.replace(at, std::string(b.from).size(), b.to);
  try {
    load_mc(text);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(b.expect), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mc.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Sweep, BadSweeps,
    ::testing::Values(
        BadSweep{"unknown_base", "bases = [\"vsc2\", \"smc1\"]", "bases = [\"vsc2\", \"smc\"]",
                 "bases = \"smc\" is not a [[run]] of this study (did you mean \"smc1\"?)",
                 "sweep \"robust\": bases"},
        BadSweep{"base_twice", "bases = [\"vsc2\", \"smc1\"]", "bases = [\"vsc2\", \"vsc2\"]",
                 "bases lists \"vsc2\" twice", "sweep \"robust\": bases"},
        BadSweep{"unknown_distribution", "{ uniform_rel = 0.2 }", "{ uniform_relative = 0.2 }",
                 "unknown key \"uniform_relative\" (did you mean \"uniform_rel\"?)",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"spread_too_large", "{ uniform_rel = 0.2 }", "{ uniform_rel = 1.5 }",
                 "random.\"plant.mc0_kg\": uniform_rel = 1.5 must be in [0, 1)",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"two_distributions", "{ uniform_rel = 0.2 }",
                 "{ uniform_rel = 0.2, normal = [1, 2] }", "two distributions",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"no_draws", "draws = 5\n", "",
                 "draws = (missing) must be an integer in [1, 100000]", "sweep \"robust\": draws"},
        BadSweep{"zero_draws", "draws = 5\n", "draws = 0\n",
                 "draws = 0 must be an integer in [1, 100000]", "sweep \"robust\": draws"},
        BadSweep{"integers_not_integers", "integers = [1, 1000000]", "integers = [1.5, 10]",
                 "must be two integers", "random.\"sensor.seed\""},
        BadSweep{"low_above_high", "integers = [1, 1000000]", "integers = [10, 1]",
                 "low must be <= high", "random.\"sensor.seed\""},
        BadSweep{"grid_and_random", "\"plant.mc0_kg\" = { uniform_rel = 0.2 }",
                 "\"plant.v_max_m_s\" = { uniform_rel = 0.2 }",
                 "\"plant.v_max_m_s\" is both a grid key and a random key", "\"plant.v_max_m_s\""},
        BadSweep{"relative_on_a_choice", "\"plant.mc0_kg\" = { uniform_rel = 0.2 }",
                 "\"plant.contact\" = { uniform_rel = 0.2 }",
                 "needs a real parameter of the base run \"vsc2\"; this one is not a real number",
                 "random.\"plant.contact\""},
        BadSweep{"relative_on_no_key", "\"plant.mc0_kg\" = { uniform_rel = 0.2 }",
                 "\"plant.mc9_kg\" = { uniform_rel = 0.2 }", "the run has no such key",
                 "random.\"plant.mc9_kg\""},
        BadSweep{"random_key_typo", "\"sensor.seed\" = { integers", "\"sensor.sed\" = { integers",
                 "unknown key \"sed\"", "sensor.sed"},
        BadSweep{"negative_seed", "seed = 11", "seed = -1", "seed = -1 must be an integer >= 0",
                 "[study]: seed"},
        BadSweep{"map_x_not_a_key", "x = \"plant.v_max_m_s\"", "x = \"plant.span_m\"",
                 "x = \"plant.span_m\" is not a key of sweep \"robust\"", "figure \"map\": x"},
        BadSweep{"map_unknown_sweep", "sweep = \"robust\"\nx", "sweep = \"robst\"\nx",
                 "sweep = \"robst\" is not a sweep of this study", "figure \"map\": sweep"},
        BadSweep{"map_unknown_metric", "y = \"max_abs_error\"", "y = \"max_abs_eror\"",
                 "(did you mean \"max_abs_error\"?)", "figure \"map\": y"},
        BadSweep{"time_figure_of_a_signal_less_case", "[[figure]]\nname = \"map\"",
                 "[[figure]]\nname = \"t\"\nruns = [\"robust_003\"]\nsignals = "
                 "[\"y\"]\n[[figure]]\nname = \"map\"",
                 "run \"robust_003\" is a case of sweep \"robust\", which writes no signals",
                 "figure \"t\": run \"robust_003\""},
        BadSweep{"bad_flag", "signals = false", "signals = \"no\"",
                 "signals = \"no\" must be true or false", "sweep \"robust\": signals"},
        BadSweep{"truncated_uniform", "{ uniform_rel = 0.2 }", "{ uniform_rel = 0.2, min = 1.0 }",
                 "min and max truncate a normal draw (normal, normal_rel); uniform_rel is "
                 "bounded by its own parameters",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"min_above_max", "{ uniform_rel = 0.2 }",
                 "{ normal_rel = 0.2, min = 9.0, max = 8.0 }", "min = 9 must be < max = 8",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"truncated_without_probability", "{ uniform_rel = 0.2 }",
                 "{ normal = [7.5, 0.125], min = 20.0 }",
                 "the truncated normal cannot be drawn: [20, inf] is 100 standard deviations",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"relative_truncation_without_probability", "{ uniform_rel = 0.2 }",
                 "{ normal_rel = 0.001, max = 1.0 }",
                 "the truncated normal cannot be drawn for the base run \"vsc2\"",
                 "random.\"plant.mc0_kg\""},
        BadSweep{"bound_not_a_number", "{ uniform_rel = 0.2 }", "{ normal_rel = 0.2, min = \"0\" }",
                 "min = \"0\" must be a finite number", "random.\"plant.mc0_kg\""}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace vsclab_test
