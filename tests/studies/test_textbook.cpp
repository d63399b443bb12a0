// The textbook sliding-mode study (studies/textbook.toml, docs/textbook.md): the observed orders
// of real sliding on the h ladders (sgn SMC max|σ| = O(h); super-twisting and the sub-optimal
// 2-VSC on σ = x1 max|σ| = O(h²), max|σ̇| = O(h)), the K = 0.8 run that does not slide, the
// boundary layer's h-independent band, x1 → 0 at the surface's rate e^{−1.5 t} within the
// sliding accuracy, reaching well before the evaluation window at every h, and the tracking
// error within the sliding accuracy.
//
// The orders come from the report's convergence tables (run_study, as test_accuracy.cpp does);
// the signal checks re-run the cases' simulators with a sink that keeps every step.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "vsclab/core/signal_sink.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/report.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

/// Every column of every row of a run (the runs are short: 16 001 rows at most).
class Recorder : public SignalSink {
 public:
  void begin(const std::vector<std::string>& columns) override {
    for (std::size_t i = 0; i < columns.size(); ++i) index_[columns[i]] = i;
    rows_.clear();
  }
  void row(ConstSpan values) override { rows_.emplace_back(values.begin(), values.end()); }
  void end() override {}
  /// The column `name` over the run.
  std::vector<double> column(const std::string& name) const {
    const std::size_t i = index_.at(name);
    std::vector<double> c;
    c.reserve(rows_.size());
    for (const auto& r : rows_) c.push_back(r[i]);
    return c;
  }

 private:
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<double>> rows_;
};

/// t, x1, x2, σ, the reference of channel 0 and its derivative, the plant input u and the
/// input disturbance d, of one run.
struct Signals {
  std::vector<double> t, x1, x2, sigma, r, r_dot, u, d;
};

/// The reaching time: the first sample after which |σ| stays within `band` to the end.
double reaching_time(const Signals& s, double band) {
  std::size_t k = s.sigma.size();
  while (k > 0 && std::fabs(s.sigma[k - 1]) <= band) --k;
  return k < s.t.size() ? s.t[k] : std::numeric_limits<double>::infinity();
}

/// max |σ| over t ≥ t0.
double max_abs_sigma_from(const Signals& s, double t0) {
  double m = 0.0;
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= t0) m = std::max(m, std::fabs(s.sigma[k]));
  return m;
}

class Textbook : public ::testing::Test {
 public:
  /// Observed order of the table's metric between rows i and i + 1.
  static double order(const std::vector<ConvergenceRow>& r, std::size_t i) {
    return std::log(r[i].metric / r[i + 1].metric) / std::log(r[i].step_s / r[i + 1].step_s);
  }

 protected:
  static void SetUpTestSuite() {
    try {
      out_ = fs::temp_directory_path() / ("vsclab_textbook_" + std::to_string(::getpid()));
      study_ = new PreparedStudy(
          load_study(fs::path(VSCLAB_SOURCE_DIR) / "studies" / "textbook.toml", builtin_catalog()));
      outcome_ = new StudyOutcome(run_study(*study_, out_, {.plots = false, .quiet = true}));
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(out_);
    delete study_;
    delete outcome_;
  }
  void SetUp() override { ASSERT_TRUE(error_.empty()) << error_; }

  /// The rows of the convergence table of `sweep` on `metric`.
  static std::vector<ConvergenceRow> rows(const std::string& sweep, const std::string& metric) {
    for (const auto& c : study_->study.report.convergence)
      if (c.sweep == sweep && c.metric == metric) return convergence_rows(*study_, *outcome_, c);
    throw std::runtime_error("no convergence table for " + sweep + " on " + metric);
  }
  static std::size_t index_of(const std::string& run) {
    const auto& runs = study_->study.runs;
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (runs[i].name == run) return i;
    throw std::runtime_error("no run " + run);
  }
  static const RunConfig& config(const std::string& run) {
    return study_->study.runs[index_of(run)];
  }
  /// Re-runs `run`'s simulator and keeps its signals at every step.
  static Signals record(const std::string& run) {
    Recorder rec;
    const RunResult result = study_->simulators[index_of(run)].run(&rec);
    if (!result.ok) throw std::runtime_error(run + " failed: " + result.reason);
    return {rec.column("t"),           rec.column("y_0"),         rec.column("y_1"),
            rec.column("sigma"),       rec.column("reference_0"), rec.column("reference_1"),
            rec.column("plant_input"), rec.column("d_input")};
  }
  /// The case names of sweep `sweep`, in ladder order.
  static std::vector<std::string> cases(const std::string& sweep) {
    std::vector<std::string> names;
    for (const auto& r : rows(sweep, "max_abs_sigma")) names.push_back(r.run);
    return names;
  }

  static fs::path out_;  ///< the study's output folder (its figures' data)
  static PreparedStudy* study_;
  static StudyOutcome* outcome_;
  static std::string error_;
};
fs::path Textbook::out_;
PreparedStudy* Textbook::study_ = nullptr;
StudyOutcome* Textbook::outcome_ = nullptr;
std::string Textbook::error_;

const char* const kLadders[] = {"smc_sgn_h",        "smc_weak_h", "smc_boundary_h",
                                "super_twisting_h", "vsc2_h",     "smc_tracking_h"};

TEST_F(Textbook, LaddersSampleTheControllerAtEveryStepFrom1e2Down) {
  for (const char* sweep : kLadders) {
    const auto r = rows(sweep, "max_abs_sigma");
    ASSERT_EQ(r.size(), 5u) << sweep;
    EXPECT_DOUBLE_EQ(r.front().step_s, 1e-2) << sweep;
    EXPECT_DOUBLE_EQ(r.back().step_s, 6.25e-4) << sweep;  // below 1.25e-3, as asked
    for (std::size_t i = 0; i < r.size(); ++i) {
      EXPECT_TRUE(r[i].ok) << r[i].run;
      EXPECT_EQ(config(r[i].run).controller_slot.sample_period_s, 0.0) << r[i].run;
      if (i + 1 < r.size()) {
        EXPECT_DOUBLE_EQ(r[i].step_s, 2.0 * r[i + 1].step_s) << r[i].run;
      }
    }
  }
}

TEST_F(Textbook, SgnSmcSlidesWithFirstOrderAccuracy) {
  const auto band = rows("smc_sgn_h", "max_abs_sigma");
  for (std::size_t i = 0; i + 1 < band.size(); ++i)
    EXPECT_NEAR(order(band, i), 1.0, 0.3) << band[i].run;
  // σ̇ = u + d + 1.5 x2 switches between about ±(K ± d): O(1), whatever h.
  const auto dot = rows("smc_sgn_h", "max_abs_sigma_dot");
  for (std::size_t i = 0; i + 1 < dot.size(); ++i) {
    EXPECT_NEAR(order(dot, i), 0.0, 0.1) << dot[i].run;
    EXPECT_GT(dot[i].metric, 2.0) << dot[i].run;
  }
}

/// Second-order real sliding: max|σ| = O(h²) and max|σ̇| = O(h), orders ± 0.3.
void expect_second_order(const std::vector<ConvergenceRow>& band,
                         const std::vector<ConvergenceRow>& dot) {
  ASSERT_EQ(band.size(), dot.size());
  for (std::size_t i = 0; i + 1 < band.size(); ++i) {
    EXPECT_NEAR(Textbook::order(band, i), 2.0, 0.3) << band[i].run;
    EXPECT_NEAR(Textbook::order(dot, i), 1.0, 0.3) << dot[i].run;
  }
}

TEST_F(Textbook, SuperTwistingSlidesWithSecondOrderAccuracy) {
  expect_second_order(rows("super_twisting_h", "max_abs_sigma"),
                      rows("super_twisting_h", "max_abs_sigma_dot"));
}

TEST_F(Textbook, SubOptimalOnX1SlidesWithSecondOrderAccuracy) {
  expect_second_order(rows("vsc2_h", "max_abs_sigma"), rows("vsc2_h", "max_abs_sigma_dot"));
  EXPECT_EQ(config("vsc2").surface.type, "error");  // σ = x1 − 0, relative degree two
}

TEST_F(Textbook, WeakGainLosesSliding) {
  // K = 0.8 < max|d| = 1: the band does not shrink with h (while K = 2's halves with it) and is
  // two orders of magnitude wider than K = 2's at the finest step.
  const auto weak = rows("smc_weak_h", "max_abs_sigma");
  const auto sgn = rows("smc_sgn_h", "max_abs_sigma");
  for (std::size_t i = 0; i + 1 < weak.size(); ++i)
    EXPECT_LT(std::fabs(order(weak, i)), 0.3) << weak[i].run;
  EXPECT_GT(weak.back().metric, 0.7 * weak.front().metric);
  EXPECT_LT(sgn.back().metric, 0.1 * sgn.front().metric);
  for (std::size_t i = 0; i < weak.size(); ++i)
    EXPECT_GT(weak[i].metric, 5.0 * sgn[i].metric) << weak[i].run;
  EXPECT_GT(weak.back().metric, 50.0 * sgn.back().metric);
  // ... and σ leaves any O(h) band again and again: no reaching time at all.
  const Signals s = record("smc_weak");
  EXPECT_GT(reaching_time(s, 10.0 * sgn.back().metric), 9.0);
}

TEST_F(Textbook, BoundaryLayerBandIsSetByTheLayerNotByH) {
  // Inside the layer u = −(K/φ) σ: σ̇ ≈ −40 σ + d, so |σ| ≈ max|d| φ/K = 0.025 at every h.
  const auto band = rows("smc_boundary_h", "max_abs_sigma");
  for (std::size_t i = 0; i + 1 < band.size(); ++i)
    EXPECT_LT(std::fabs(order(band, i)), 0.02) << band[i].run;
  for (const auto& r : band) EXPECT_NEAR(r.metric, 0.025, 0.0025) << r.run;
}

/// The reaching time of a run: when |σ| enters twice its band over the evaluation window for
/// good. The band is that of the window, so reaching a second before the window opens says the
/// window holds only sliding (what the ladders measure), not the end of a reaching phase.
double reaching_of(const Signals& s, double window_start_s) {
  return reaching_time(s, 2.0 * max_abs_sigma_from(s, window_start_s));
}

TEST_F(Textbook, EveryRunReachesItsBandASecondBeforeTheWindowAtEveryStep) {
  std::vector<std::string> runs = {"smc_sgn", "smc_boundary", "super_twisting", "vsc2",
                                   "smc_tracking"};
  for (const char* sweep :
       {"smc_sgn_h", "smc_boundary_h", "super_twisting_h", "vsc2_h", "smc_tracking_h"})
    for (const auto& c : cases(sweep)) runs.push_back(c);
  for (const auto& run : runs) {
    const double window = config(run).settings.t_eval_start_s;
    EXPECT_LT(reaching_of(record(run), window), window - 1.0) << run;
  }
}

/// After reaching (t_r), x1' = σ − 1.5 x1 gives
///   x1(t) = x1(t_r) e^{−1.5 (t − t_r)} + ∫ e^{−1.5 (t − s)} σ(s) ds,
/// within S/1.5 of the surface's exponential, S = max|σ| after t_r.
void expect_surface_rate(const std::string& run, const Signals& s, double window_start_s) {
  const double t_r = reaching_of(s, window_start_s);
  ASSERT_LT(t_r, window_start_s) << run;
  const double sliding = max_abs_sigma_from(s, t_r);
  std::size_t r = 0;
  while (s.t[r] < t_r) ++r;
  // a decay several times the allowed deviation: the check could fail
  ASSERT_GT(std::fabs(s.x1[r]), 4.0 * sliding / 1.5) << run;
  double worst = 0.0;
  for (std::size_t k = r; k < s.t.size(); ++k)
    worst = std::max(worst, std::fabs(s.x1[k] - s.x1[r] * std::exp(-1.5 * (s.t[k] - t_r))));
  EXPECT_LE(worst, sliding / 1.5) << run;
  EXPECT_GT(worst, 0.0) << run;
}

TEST_F(Textbook, X1DecaysAtTheSurfaceRateAfterReachingAtEveryStep) {
  for (const char* sweep : {"smc_sgn_h", "super_twisting_h", "smc_boundary_h"})
    for (const auto& c : cases(sweep))
      expect_surface_rate(c, record(c), config(c).settings.t_eval_start_s);
  for (const char* run : {"smc_sgn", "super_twisting", "smc_boundary"})
    expect_surface_rate(run, record(run), config(run).settings.t_eval_start_s);
}

TEST_F(Textbook, SuperTwistingPerturbationStaysWithinItsBoundAfterReaching) {
  // σ' = u + φ, φ = d + 1.5 x2: the gains are designed for |φ'| = |d' + 1.5 x2'| ≤ C = 6.5
  // (docs/textbook.md); x2' = u + d exactly (no saturation), d' = 2 cos 2t.
  const Signals s = record("super_twisting");
  const double t_r = reaching_of(s, 3.0);
  double worst = 0.0;
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= t_r)
      worst = std::max(worst, std::fabs(2.0 * std::cos(2.0 * s.t[k]) + 1.5 * (s.u[k] + s.d[k])));
  EXPECT_LE(worst, std::get<double>(config("super_twisting").controller.params.at("C")));
  EXPECT_GT(worst, 2.0);  // ḋ alone reaches 2: the bound is used, not vacuous
}

TEST_F(Textbook, X1DecaysAtTheSurfaceRateNotAnother) {
  // The check above with the wrong rate (e^{−t} instead of e^{−1.5 t}) fails by far: x1 leaves
  // the band around that exponential by 5 times its width.
  const Signals s = record("smc_sgn");
  const double t_r = reaching_of(s, 3.0);
  std::size_t r = 0;
  while (s.t[r] < t_r) ++r;
  double worst = 0.0;
  for (std::size_t k = r; k < s.t.size(); ++k)
    worst = std::max(worst, std::fabs(s.x1[k] - s.x1[r] * std::exp(-1.0 * (s.t[k] - t_r))));
  EXPECT_GT(worst, 5.0 * max_abs_sigma_from(s, t_r) / 1.5);
}

TEST_F(Textbook, LowPassedCommandIsTheEquivalentControl) {
  // On the surface u_eq = −d − 1.5 x2, and |1.5 x2| < 0.02 after 3 s: the command low-passed with
  // τ = 50 ms (figures/equivalent_control.dat) follows the same filter's response to −sin 2t,
  // −(sin ωt − ωτ cos ωt)/(1 + ω²τ²), to within the filtered relay's ripple (≈ 2K h/τ / 2) and
  // that 0.02; the response to +sin 2t (the wrong sign) is 2 away.
  std::ifstream in(out_ / "figures" / "equivalent_control.dat");
  ASSERT_TRUE(in) << "no figures/equivalent_control.dat";
  const double w = 2.0, tau = 0.05;
  double to_minus_d = 0.0, to_plus_d = 0.0;
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    double t = 0.0, u = 0.0;
    char comma = 0;
    std::istringstream(line) >> t >> comma >> u;
    if (t < 3.0) continue;
    const double lp = (std::sin(w * t) - w * tau * std::cos(w * t)) / (1.0 + w * w * tau * tau);
    to_minus_d = std::max(to_minus_d, std::fabs(u + lp));
    to_plus_d = std::max(to_plus_d, std::fabs(u - lp));
    ++n;
  }
  EXPECT_EQ(n, 7001u);  // every step of t in [3, 10] at h = 1e-3
  EXPECT_LT(to_minus_d, 0.07);
  EXPECT_GT(to_plus_d, 1.8);
}

TEST_F(Textbook, TrackingErrorWithinTheSlidingAccuracyAfterReaching) {
  const auto sigma = rows("smc_tracking_h", "max_abs_sigma");
  const auto error = rows("smc_tracking_h", "max_abs_error");
  ASSERT_EQ(sigma.size(), error.size());
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    // e' + 1.5 e = σ: after the reaching transient, |e| ≤ max|σ| / 1.5.
    EXPECT_LE(error[i].metric, sigma[i].metric / 1.5) << error[i].run;
    if (i + 1 < sigma.size()) {
      EXPECT_NEAR(order(sigma, i), 1.0, 0.3) << sigma[i].run;
    }
  }
  EXPECT_LT(error.back().metric, 0.1 * error.front().metric);  // it shrinks with h
  for (const auto& c : cases("smc_tracking_h")) {
    const Signals s = record(c);
    for (std::size_t k = 0; k < s.t.size(); k += 97) {  // r = sin t, channel 1 its derivative
      ASSERT_NEAR(s.r[k], std::sin(s.t[k]), 1e-12) << c;
      ASSERT_NEAR(s.r_dot[k], std::cos(s.t[k]), 1e-12) << c;
    }
  }
}

}  // namespace
}  // namespace vsclab
