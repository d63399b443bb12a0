// Signal sources: the table's interpolation and CSV files, the noise's determinism and
// statistics, the sum, every refused parameter, and the catalog entries.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sources_test_support.h"
#include "vsclab/core/error.h"
#include "vsclab/core/sources/chirp_source.h"
#include "vsclab/core/sources/constant_source.h"
#include "vsclab/core/sources/noise_source.h"
#include "vsclab/core/sources/ramp_source.h"
#include "vsclab/core/sources/sine_source.h"
#include "vsclab/core/sources/square_source.h"
#include "vsclab/core/sources/step_source.h"
#include "vsclab/core/sources/sum_source.h"
#include "vsclab/core/sources/table_source.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

/// Runs `build` and expects a ParamError on `key` whose message names the key and holds `rule`.
void expect_param_error(const std::function<void()>& build, const std::string& key,
                        const std::string& rule) {
  try {
    build();
    ADD_FAILURE() << "no error for " << key;
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_TRUE(contains(e.what(), key + " = ")) << e.what();
    EXPECT_TRUE(contains(e.what(), rule)) << e.what();
  }
}

std::unique_ptr<const Source> create(const std::string& type, const ParamMap& params) {
  return make_builtin_catalog().sources.create(type, params);
}

// ---- table ------------------------------------------------------------------------------

void expect_table_020(const TableSource& s) {  // the points (0, 2), (1, 4), (3, 0)
  EXPECT_EQ(s.derivative_order(), 1);
  EXPECT_EQ(s.evaluate(-1.0).value, 2.0);  // the first value held
  EXPECT_EQ(s.evaluate(-1.0).d1, 0.0);
  EXPECT_EQ(s.evaluate(0.0).value, 2.0);
  EXPECT_EQ(s.evaluate(0.0).d1, 2.0);  // the right-hand slope at a knot
  EXPECT_DOUBLE_EQ(s.evaluate(0.25).value, 2.5);
  EXPECT_EQ(s.evaluate(1.0).value, 4.0);
  EXPECT_EQ(s.evaluate(1.0).d1, -2.0);
  EXPECT_DOUBLE_EQ(s.evaluate(2.5).value, 1.0);
  EXPECT_EQ(s.evaluate(3.0).value, 0.0);  // the last value held
  EXPECT_EQ(s.evaluate(3.0).d1, 0.0);
  EXPECT_EQ(s.evaluate(1e9).value, 0.0);
  EXPECT_EQ(s.evaluate(2.5).d2, 0.0);
}

TEST(coreSources, TableInterpolatesLinearlyAndHoldsItsEnds) {
  const TableSource s({.times_s = {0.0, 1.0, 3.0}, .values = {2.0, 4.0, 0.0}});
  expect_table_020(s);
  // ṙ is the slope of each piece: differences of a linear piece are exact up to rounding.
  expect_derivatives(s, {-2.0, 0.3, 0.9, 1.2, 2.9, 5.0}, 1e-4, 1e-9, 0.0);
}

class coreSourcesTableFile : public ::testing::Test {
 protected:
  fs::path write(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const fs::path p = fs::temp_directory_path() /
                       ("vsclab_table_" + std::to_string(::getpid()) + "_" + info->name() + ".csv");
    std::ofstream(p, std::ios::binary) << text;
    files_.push_back(p);
    return p;
  }
  void TearDown() override {
    for (const auto& p : files_) fs::remove(p);
  }
  static TableSource from(const fs::path& p) { return TableSource({.file = p.string()}); }
  /// A ParamError on `file` whose message holds the path and `what`.
  static void expect_refused(const fs::path& p, const std::string& what) {
    expect_param_error([&] { from(p); }, "file", what);
    expect_param_error([&] { from(p); }, "file", p.string());
  }
  std::vector<fs::path> files_;
};

TEST_F(coreSourcesTableFile, ReadsPointsWithOrWithoutAHeader) {
  expect_table_020(from(write("0,2\n1,4\n3,0\n")));
  expect_table_020(from(write("t_s,value\n0, 2\n1 , 4.0\n3,0")));  // no final newline
  // CRLF line ends, a byte-order mark, blank lines, signs and exponents.
  expect_table_020(from(write("\xEF\xBB\xBFtime,r\r\n\r\n+0,2e0\r\n1,+4\r\n\r\n3e0,-0\r\n")));
  const TableSource s = from(write("0,2\n1,4\n3,0\n"));
  EXPECT_EQ(s.times_s(), (std::vector<double>{0.0, 1.0, 3.0}));
  EXPECT_EQ(s.values(), (std::vector<double>{2.0, 4.0, 0.0}));
}

TEST_F(coreSourcesTableFile, RefusesAMissingOrMalformedFileNamingTheLine) {
  expect_refused(fs::temp_directory_path() / "vsclab_no_such_table.csv", "no such file");
  expect_refused(fs::temp_directory_path(), "not a regular file");
  expect_refused(write("t,value\n0,1\n1;2\n"), "line 3 \"1;2\": expected two comma-separated");
  expect_refused(write("0,1,5\n1,2\n"), "line 1 \"0,1,5\": expected two comma-separated");
  expect_refused(write("0,1\n1,abc\n"), "line 2 \"1,abc\": the value is not a finite number");
  expect_refused(write("0,1\nx,2\n"), "line 2 \"x,2\": the time is not a finite number");
  expect_refused(write("0,1\n1,nan\n"), "the value is not a finite number");
  expect_refused(write("0,1\n2,2\n\n1,3\n"),
                 "line 4 \"1,3\": times must be strictly increasing (t = 1 after t = 2)");
  expect_refused(write("0,1\n0,2\n"), "times must be strictly increasing");
  expect_refused(write("t,value\n0,1\n"), "must hold at least 2 points (t, value); it has 1");
  expect_refused(write(""), "it has 0");
}

TEST(coreSources, TableRefusesBadInlinePoints) {
  using P = TableSourceParams;
  auto build = [](P p) { return [p] { TableSource s(p); }; };
  expect_param_error(build({.times_s = {0, 2, 1}, .values = {1, 2, 3}}), "times_s",
                     "must satisfy times_s strictly increasing");
  expect_param_error(build({.times_s = {0, 1, 1}, .values = {1, 2, 3}}), "times_s",
                     "strictly increasing");
  expect_param_error(build({.times_s = {0, 1, 2}, .values = {1, 2}}), "values",
                     "must satisfy values has one entry per time in times_s");
  expect_param_error(build({.times_s = {0}, .values = {1}}), "times_s",
                     "times_s has at least 2 points when they are inline");
  const std::string one_of = "must satisfy exactly one of: the points inline";
  expect_param_error(build({}), "file", one_of);  // neither
  expect_param_error(build({.times_s = {0, 1}, .values = {1, 2}, .file = "points.csv"}), "file",
                     one_of);  // both, refused before the file is looked for
  expect_param_error(build({.values = {1, 2}, .file = "points.csv"}), "file", one_of);
  // The same rules from a study's parameter map.
  expect_param_error(
      [] {
        create("table",
               {{"times_s", std::vector<double>{3, 1}}, {"values", std::vector<double>{0, 1}}});
      },
      "times_s", "strictly increasing");
  expect_param_error([] { create("table", {}); }, "file", one_of);
}

// ---- noise ------------------------------------------------------------------------------

TEST(coreSources, NoiseIsAPureFunctionOfSeedAndTime) {
  const NoiseSource a({.period_s = 0.01, .seed = 7});
  const NoiseSource b({.period_s = 0.01, .seed = 7});
  const NoiseSource c({.period_s = 0.01, .seed = 8});
  EXPECT_EQ(a.derivative_order(), 0);
  int same_as_other_seed = 0;
  for (double t : grid(-5.0, 5.0, 1000)) {
    const SourceValue v = a.evaluate(t);
    EXPECT_EQ(v.value, a.evaluate(t).value);  // the same call twice
    EXPECT_EQ(v.value, b.evaluate(t).value);  // another object, the same seed
    EXPECT_EQ(v.d1, 0.0);
    EXPECT_EQ(v.d2, 0.0);
    same_as_other_seed += v.value == c.evaluate(t).value;
  }
  EXPECT_EQ(same_as_other_seed, 0);
}

TEST(coreSources, NoiseIsHeldForItsPeriodAlsoBeforeTimeZero) {
  const double period = 0.25;
  const NoiseSource s({.distribution = "gaussian", .period_s = period, .seed = 3});
  int changes = 0;
  for (int j = -8; j < 8; ++j) {
    const double held = s.evaluate((j + 0.5) * period).value;
    for (double frac : {0.01, 0.3, 0.77, 0.99})
      EXPECT_EQ(s.evaluate((j + frac) * period).value, held) << j << " " << frac;
    changes += held != s.evaluate((j + 1.5) * period).value;
  }
  EXPECT_EQ(changes, 16);  // every hold has its own value, −1 (t in [−P, 0)) and 0 too
}

struct Stats {
  double mean = 0, var = 0, lag1 = 0, min = 1e300, max = -1e300, within_1sd = 0;
};

/// Statistics of n = 100000 consecutive held values of `s` (one sample per hold).
Stats noise_stats(const NoiseSource& s, double sd) {
  const int n = 100000;
  const double period = s.params().period_s, mean = s.params().mean;
  std::vector<double> x(n);
  for (int j = 0; j < n; ++j) x[j] = s.evaluate((j - n / 2 + 0.5) * period).value;
  Stats st;
  for (double v : x) st.mean += v / n;
  for (int j = 0; j < n; ++j) {
    const double d = x[j] - st.mean;
    st.var += d * d / n;
    if (j > 0) st.lag1 += d * (x[j - 1] - st.mean) / n;
    st.min = std::min(st.min, x[j]), st.max = std::max(st.max, x[j]);
    st.within_1sd += (std::fabs(x[j] - mean) < sd) / static_cast<double>(n);
  }
  st.lag1 /= st.var;
  return st;
}

// Bounds of 5 standard errors for n = 100000 independent values: the mean within 5 σ/√n; the
// variance within 5 √(Var(X²)/n), Var(X²) = 4a⁴/45 for a uniform half-width a and 2σ⁴ for a
// Gaussian; the lag-1 correlation within 5/√n; a binomial fraction p within 5 √(p(1−p)/n).
TEST(coreSources, UniformNoiseHasItsMeanVarianceAndRange) {
  const double a = 0.4, m = 1.25, n = 100000;
  const Stats st = noise_stats(NoiseSource({.amplitude = a, .period_s = 1e-3, .mean = m}), a);
  EXPECT_NEAR(st.mean, m, 5 * a / std::sqrt(3 * n));
  EXPECT_NEAR(st.var, a * a / 3, 5 * std::sqrt(4.0 / 45) * a * a / std::sqrt(n));
  EXPECT_NEAR(st.lag1, 0.0, 5 / std::sqrt(n));
  EXPECT_GE(st.min, m - a);
  EXPECT_LE(st.max, m + a);
  EXPECT_LT(st.min, m - 0.999 * a);  // the whole range is used
  EXPECT_GT(st.max, m + 0.999 * a);
}

TEST(coreSources, GaussianNoiseHasItsMeanVarianceAndShape) {
  const double sd = 0.3, m = -2.0, n = 100000, p = 0.682689492137;  // P(|z| < 1)
  const Stats st = noise_stats(
      NoiseSource({.distribution = "gaussian", .std_dev = sd, .period_s = 0.02, .mean = m}), sd);
  EXPECT_NEAR(st.mean, m, 5 * sd / std::sqrt(n));
  EXPECT_NEAR(st.var, sd * sd, 5 * std::sqrt(2.0) * sd * sd / std::sqrt(n));
  EXPECT_NEAR(st.lag1, 0.0, 5 / std::sqrt(n));
  // A uniform of the same variance would give 1/√3 ≈ 0.577 here.
  EXPECT_NEAR(st.within_1sd, p, 5 * std::sqrt(p * (1 - p) / n));
}

// ---- sum --------------------------------------------------------------------------------

TEST(coreSources, SumAddsItsTermsAndTheirDerivatives) {
  const auto c = std::make_shared<const ConstantSource>(ConstantSource::Params{.value = 1.0});
  const auto sine = std::make_shared<const SineSource>(
      SineSource::Params{.amplitude = 0.5, .frequency_hz = 2.0, .phase_rad = 0.1});
  const auto ramp =
      std::make_shared<const RampSource>(RampSource::Params{.slope_per_s = 3.0, .t_start_s = 0.5});
  const SumSource sum({c, sine, ramp});
  EXPECT_EQ(sum.derivative_order(), 2);
  EXPECT_EQ(sum.terms().size(), 3u);
  for (double t : {-1.0, 0.0, 0.4, 0.6, 2.3}) {
    const SourceValue v = sum.evaluate(t), s = sine->evaluate(t), r = ramp->evaluate(t);
    EXPECT_DOUBLE_EQ(v.value, 1.0 + s.value + r.value) << t;
    EXPECT_DOUBLE_EQ(v.d1, s.d1 + r.d1) << t;
    EXPECT_DOUBLE_EQ(v.d2, s.d2 + r.d2) << t;
  }
  expect_derivatives(sum, {-1.0, 0.3, 0.7, 2.0}, 1e-5, 1e-7, 1e-6);
}

TEST(coreSources, SumGivesOnlyTheDerivativesEveryTermGives) {
  const auto sine = std::make_shared<const SineSource>(SineSource::Params{});
  const auto table = std::make_shared<const TableSource>(
      TableSource::Params{.times_s = {0.0, 1.0}, .values = {0.0, 2.0}});
  const auto noise = std::make_shared<const NoiseSource>(NoiseSource::Params{});
  const SumSource with_table({sine, table});
  EXPECT_EQ(with_table.derivative_order(), 1);
  const double t = 0.3;
  EXPECT_DOUBLE_EQ(with_table.evaluate(t).d1, sine->evaluate(t).d1 + 2.0);
  EXPECT_NE(sine->evaluate(t).d2, 0.0);
  EXPECT_EQ(with_table.evaluate(t).d2, 0.0);  // not given: the table has no r̈
  const SumSource with_noise({sine, noise});
  EXPECT_EQ(with_noise.derivative_order(), 0);
  EXPECT_EQ(with_noise.evaluate(t).d1, 0.0);
  EXPECT_DOUBLE_EQ(with_noise.evaluate(t).value,
                   sine->evaluate(t).value + noise->evaluate(t).value);
}

TEST(coreSources, SumRefusesNoTermsAnEmptyTermAndParameters) {
  EXPECT_THROW(SumSource({}), ConfigError);
  EXPECT_THROW(SumSource({std::make_shared<const ConstantSource>(), nullptr}), ConfigError);
  try {
    create("sum", {});
    ADD_FAILURE() << "sum built from parameters";
  } catch (const ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "sum: give its terms = [{ type = ... }, ...]")) << e.what();
  }
}

// ---- refused parameters, catalog --------------------------------------------------------

struct BadParameter {
  std::string type;
  ParamMap params;
  std::string key, rule;
};

TEST(coreSources, BadParametersAreRefusedWithTheKeyAndTheRule) {
  const std::vector<BadParameter> cases = {
      {"sine", {{"frequency_hz", -2.0}}, "frequency_hz", "must be > 0 (Hz)"},
      {"sine", {{"frequency_hz", 0.0}}, "frequency_hz", "must be > 0 (Hz)"},
      {"square", {{"duty", 1.0}}, "duty", "must be in (0, 1)"},
      {"square", {{"duty", 0.0}}, "duty", "must be in (0, 1)"},
      {"square", {{"frequency_hz", -1.0}}, "frequency_hz", "must be > 0 (Hz)"},
      {"chirp", {{"f0_hz", -0.5}}, "f0_hz", "must be > 0 (Hz)"},
      {"chirp", {{"f1_hz", 0.0}}, "f1_hz", "must be > 0 (Hz)"},
      {"chirp", {{"t1_s", 0.0}}, "t1_s", "must be > 0 (s)"},
      {"noise", {{"period_s", 0.0}}, "period_s", "must be > 0 (s)"},
      {"noise", {{"seed", std::int64_t{-1}}}, "seed", "must be an integer >= 0"},
      {"noise", {{"std_dev", -1.0}}, "std_dev", "must be >= 0"},
      {"noise",
       {{"distribution", std::string("normal")}},
       "distribution",
       "must be one of: uniform, gaussian"},
      {"step", {{"t_step_s", std::nan("")}}, "t_step_s", "must be a finite number (s)"},
  };
  for (const auto& c : cases) expect_param_error([&] { create(c.type, c.params); }, c.key, c.rule);
  // The same rule when a component is built in C++.
  expect_param_error([] { SineSource({.frequency_hz = -1.0}); }, "frequency_hz", "must be > 0");
  EXPECT_THROW(create("ramp", {{"slope", 1.0}}), ConfigError);  // unknown key
}

TEST(coreSources, EverySourceIsInTheCatalogWithItsSchema) {
  const Catalog catalog = make_builtin_catalog();
  auto names_of = [](const std::vector<ParamSpec>& specs) {
    std::vector<std::string> out;
    for (const auto& s : specs) out.push_back(s.name);
    return out;
  };
  // Each entry's parameters, written out here: the registry's list is its schema's (add_component
  // copies it), so comparing the two would compare a list with itself.
  using Names = std::vector<std::string>;
  auto expect_entry = [&](const std::string& name, const Names& params, int order) {
    ASSERT_TRUE(catalog.sources.contains(name)) << name;
    const auto& e = catalog.sources.at(name);
    EXPECT_FALSE(e.description.empty()) << name;
    EXPECT_EQ(names_of(e.params), params) << name;
    if (order < 0) return;  // no default
    const auto s = catalog.sources.create(name);
    EXPECT_EQ(s->type_name(), name);
    EXPECT_EQ(s->derivative_order(), order) << name;
  };
  expect_entry("constant", {"value"}, 2);
  expect_entry("step", {"initial_value", "final_value", "t_step_s"}, 2);
  expect_entry("ramp", {"initial_value", "slope_per_s", "t_start_s"}, 2);
  expect_entry("sine", {"amplitude", "frequency_hz", "phase_rad", "offset"}, 2);
  expect_entry("chirp", {"amplitude", "f0_hz", "f1_hz", "t1_s", "phase_rad", "offset"}, 2);
  expect_entry("square", {"amplitude", "frequency_hz", "duty", "phase_rad", "offset"}, 2);
  expect_entry("noise", {"distribution", "amplitude", "std_dev", "period_s", "seed", "mean"}, 0);
  expect_entry("table", {"times_s", "values", "file"}, -1);
  EXPECT_EQ(catalog.sources.at("table").rules.size(), 4u);
  expect_entry("sum", {}, -1);
  // The factory builds from a study's parameters: a sine with A = 2 at its peak.
  const auto s = catalog.sources.create("sine", {{"amplitude", 2.0}, {"frequency_hz", 0.25}});
  EXPECT_NEAR(s->evaluate(1.0).value, 2.0, 1e-15);
  const auto t = catalog.sources.create("table", {{"times_s", std::vector<double>{0, 1, 3}},
                                                  {"values", std::vector<double>{2, 4, 0}}});
  EXPECT_DOUBLE_EQ(t->evaluate(2.5).value, 1.0);
}

}  // namespace
}  // namespace vsclab
