// [[specification]] (docs/certificates.md): the counts, least robustness and certificate that
// report.md and tuning.md print, against the same quantities computed here from the runs' raw
// metrics and Boost.Math's inverse incomplete beta function; a grid sweep gets counts and no
// certificate; bad tables are refused with exit 2 at file:line:col and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "../test_constants.h"
#include "cli_support.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"
#include "vsclab/studies/tuning.h"

namespace {

namespace fs = std::filesystem;
using vsclab_test::cli;
using vsclab_test::scratch;
using vsclab_test::slurp;

using vsclab_test::kData;

struct Expected {
  std::size_t n = 0, k = 0;
  double least = std::numeric_limits<double>::infinity();
  double eps = 1.0;
};

/// `settled` computed from the raw metrics: max_abs_error <= 0.0032 (margin unit 0.0032) and
/// rms_error <= 0.002 (unit 0.001), on the cases of `sweep` made from `base`.
Expected settled(const vsclab::PreparedStudy& ps, const vsclab::StudyOutcome& o,
                 const std::string& sweep, const std::string& base, double beta) {
  Expected e;
  const auto sc = std::find_if(ps.study.sweeps.begin(), ps.study.sweeps.end(),
                               [&](const vsclab::SweepConfig& s) { return s.name == sweep; });
  EXPECT_NE(sc, ps.study.sweeps.end()) << sweep;
  for (std::size_t c = 0; sc != ps.study.sweeps.end() && c < sc->runs.size(); ++c) {
    if (sc->bases[sc->case_base[c]] != base) continue;
    const auto& m = o.runs[sc->runs[c]].result.metrics;
    const double a = (0.0032 - m.value("max_abs_error")) / 0.0032;
    const double b = (0.002 - m.value("rms_error")) / 0.001;
    e.n += 1;
    e.k += std::min(a, b) < 0.0 ? 1 : 0;
    e.least = std::min({e.least, a, b});
  }
  if (e.k < e.n)
    e.eps =
        boost::math::ibetac_inv(static_cast<double>(e.k + 1), static_cast<double>(e.n - e.k), beta);
  return e;
}

/// The row "| <name> | N | k | ρ | ε % |" of a certificate table in `text`, after `after`.
std::vector<double> row_numbers(const std::string& text, const std::string& after,
                                const std::string& name) {
  const auto from = text.find(after);
  EXPECT_NE(from, std::string::npos) << after;
  const std::regex row("\\| " + name +
                       " \\| ([0-9]+) \\| ([0-9]+) \\| ([-0-9.e]+) \\| ([0-9.e-]+) %");
  std::smatch m;
  const std::string rest = text.substr(from == std::string::npos ? 0 : from);
  if (!std::regex_search(rest, m, row)) {
    ADD_FAILURE() << "no row " << name << " after " << after;
    return {};
  }
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]) / 100.0};
}

void expect_row(const std::vector<double>& got, const Expected& e) {
  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0], static_cast<double>(e.n));
  EXPECT_EQ(got[1], static_cast<double>(e.k));
  EXPECT_NEAR(got[2], e.least, 5e-4 * std::abs(e.least) + 1e-12);  // printed to 4 digits
  EXPECT_NEAR(got[3], e.eps, 5e-3 * e.eps);                        // printed to 3 digits
}

class Specification : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("specification", "run"));
    ps_ = new vsclab::PreparedStudy(
        vsclab::load_study(kData / "spec_msd.toml", vsclab::make_builtin_catalog(), {}));
    vsclab::RunOptions opt;
    opt.plots = false;
    opt.quiet = true;
    opt.threads = 2;
    outcome_ = new vsclab::StudyOutcome(vsclab::run_study(*ps_, *dir_, opt));
  }
  static void TearDownTestSuite() {
    delete outcome_;
    delete ps_;
    delete dir_;
  }
  static fs::path* dir_;
  static vsclab::PreparedStudy* ps_;
  static vsclab::StudyOutcome* outcome_;
};
fs::path* Specification::dir_ = nullptr;
vsclab::PreparedStudy* Specification::ps_ = nullptr;
vsclab::StudyOutcome* Specification::outcome_ = nullptr;

TEST_F(Specification, SweepReportCertifiesEachBaseFromItsRawCounts) {
  const std::string report = slurp(*dir_ / "report.md");
  const std::string section = "## Sweep masses ";
  const Expected full = settled(*ps_, *outcome_, "masses", "open_loop", 0.01);
  const Expected weak = settled(*ps_, *outcome_, "masses", "weak", 0.01);
  EXPECT_EQ(full.n, 24u);
  EXPECT_GT(weak.k, full.k);  // the bounds split the draws: the test sees violations counted
  EXPECT_LT(weak.k, weak.n);
  expect_row(row_numbers(report, section, "open_loop"), full);
  expect_row(row_numbers(report, section, "weak"), weak);
  EXPECT_NE(report.find("with confidence 1 − β = 99 %"), std::string::npos);
  // epsilon = 0.05 at β = 0.01: (1 − ε)^N <= β from N = ⌈ln β / ln(1 − ε)⌉ without a violation.
  const auto n0 = static_cast<int>(std::ceil(std::log(0.01) / std::log1p(-0.05)));
  EXPECT_NE(report.find("Certifying ε ≤ 5 % at 99 % confidence takes at least " +
                        std::to_string(n0) + " scenarios without a violation"),
            std::string::npos)
      << n0;
}

TEST_F(Specification, GridSweepGetsCountsAndNoCertificate) {
  const std::string report = slurp(*dir_ / "report.md");
  const auto at = report.find("## Sweep grid ");
  ASSERT_NE(at, std::string::npos);
  const std::string section = report.substr(at, report.find("## ", at + 3) - at);
  EXPECT_NE(section.find("no certificate"), std::string::npos) << section;
  EXPECT_EQ(section.find("random_only"), std::string::npos) << "checked on a sweep not listed";
  EXPECT_EQ(section.find(" ε "), std::string::npos) << section;
  // The counts row "| open_loop | N | k | ρ |", against the raw metrics of the grid's cases.
  const Expected e = settled(*ps_, *outcome_, "grid", "open_loop", 0.01);
  ASSERT_EQ(e.n, 3u);
  const std::regex row("\\| open_loop \\| ([0-9]+) \\| ([0-9]+) \\| ([-0-9.e]+) \\|\n");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(section, m, row)) << section;
  EXPECT_EQ(std::stoul(m[1]), e.n);
  EXPECT_EQ(std::stoul(m[2]), e.k);
  EXPECT_NEAR(std::stod(m[3]), e.least, 5e-4 * std::abs(e.least) + 1e-12);  // 4 digits
}

TEST(SpecificationTuning, TuningReportCertifiesTheStartOnTheValidationSet) {
  const auto dir = scratch("specification", "tune");
  const auto catalog = vsclab::make_builtin_catalog();
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = 2;
  vsclab::tune_study(kData / "spec_msd.toml", catalog, {}, dir / "tune", opt);
  // The start design is the base run as written: its validation runs are the validation
  // sweep's cases of `vsclab run`.
  const auto ps = vsclab::load_study(kData / "spec_msd.toml", catalog, {});
  const auto o = vsclab::run_study(ps, dir / "run", opt);
  const std::string report = slurp(dir / "tune" / "tuning.md");
  expect_row(row_numbers(report, "Specification `settled`", "start"),
             settled(ps, o, "masses_validation", "open_loop", 0.01));
  EXPECT_EQ(row_numbers(report, "Specification `settled`", "tuned").size(), 4u);
}

struct BadSpec {
  const char* what;
  const char* from;
  const char* to;
  const char* message;
};

TEST(SpecificationTable, BadOnesAreRefusedWithExit2AtTheirLocation) {
  const BadSpec cases[] = {
      BadSpec{"unknown_metric", "metric = \"rms_error\", max", "metric = \"rms_eror\", max",
              "require.metric = \"rms_eror\" is not a metric"},
      BadSpec{"beta_above_one", "beta = 0.01", "beta = 1.5", "beta = 1.5 must be"},
      BadSpec{"beta_zero", "beta = 0.01", "beta = 0", "beta = 0 must be"},
      BadSpec{"epsilon_above_one", "epsilon = 0.05", "epsilon = 1.5", "epsilon = 1.5 must be"},
      BadSpec{"epsilon_zero", "epsilon = 0.05", "epsilon = 0.0", "epsilon = 0 must be in (0, 1)"},
      BadSpec{"unknown_sweep", "sweeps = [\"masses\"]", "sweeps = [\"mases\"]",
              "sweeps: \"mases\" is not a [[sweep]] of the study"},
      BadSpec{"both_bounds", "min = 0.0095", "min = 0.0095, max = 1.0",
              "exactly one of max (metric <= max) and min"},
      BadSpec{"unknown_key", "beta = 0.01", "betta = 0.01", "unknown key \"betta\""},
      BadSpec{"bad_scale", "scale = 0.001", "scale = -1.0", "require: scale = -1 must be > 0"},
      BadSpec{"empty_require", "require = [{ metric = \"max_output\", min = 0.0095 }]",
              "require = []", "require must be a non-empty array"}};
  for (const BadSpec& b : cases) {
    SCOPED_TRACE(b.what);
    const auto dir = scratch("specification", std::string("bad_") + b.what);
    std::string text = slurp(kData / "spec_msd.toml");
    const auto at = text.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.from;
    text.replace(at, std::string(b.from).size(), b.to);
    const auto file = dir / "spec.toml";
    std::ofstream(file) << text;
    const auto r = cli("run " + file.string() + " --out " + (dir / "out").string() + " -q");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex(file.string() + ":[0-9]+:[0-9]+: "))) << r.out;
    EXPECT_NE(r.out.find(b.message), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "out" / "report.md"));
  }
}

}  // namespace
