// `vsclab falsify` (docs/falsification.md) on tests/studies/data/falsify_msd.toml, where the
// answers are known analytically: CMA-ES finds the interior minimiser of a specification's
// robustness (u0 = 1 N) and DE the face maximiser of a metric (u0 = 3 N) within stated
// tolerances; the random baseline runs on the same budget; the evaluation table is the same
// bytes on 1 and 2 threads and when run again into the same folder (resumed from the batches'
// journals); worst.toml reruns to the value found; bad [[falsify]] sections exit 2 at
// file:line:col with nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "../test_constants.h"
#include "cli_support.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/falsify.h"

namespace {

namespace fs = std::filesystem;
using vsclab_test::cli;
using vsclab_test::scratch;
using vsclab_test::slurp;

using vsclab_test::kData;

vsclab::FalsifyOutcome falsify(const fs::path& out, int threads) {
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = threads;
  return vsclab::falsify_study(kData / "falsify_msd.toml", vsclab::make_builtin_catalog(), {}, out,
                               opt);
}

/// The rows of evaluations.csv of one search: u0 and the value column.
std::vector<std::pair<double, double>> rows_of(const fs::path& csv, const std::string& search) {
  // evaluation,search,batch,controller.u0,plant.mass_kg,<value>,...
  const auto rows = vsclab_test::csv_rows(csv);
  std::vector<std::pair<double, double>> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string>& f = rows[r];
    if (f.size() == 8 && f[1] == search) out.emplace_back(std::stod(f[3]), std::stod(f[5]));
  }
  return out;
}

class Falsify : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(scratch("falsify", "known"));
    outcome_ = new vsclab::FalsifyOutcome(falsify(*dir_ / "j2", 2));
  }
  static void TearDownTestSuite() {
    delete outcome_;
    delete dir_;
  }
  static fs::path* dir_;
  static vsclab::FalsifyOutcome* outcome_;
};
fs::path* Falsify::dir_ = nullptr;
vsclab::FalsifyOutcome* Falsify::outcome_ = nullptr;

TEST_F(Falsify, FindsTheKnownWorstScenarios) {
  // notch, CMA-ES: ρ = (|0.01 − u0/100| − 0.005)/0.005 once the transient has died out, least
  // (−1) at u0 = 1 N, inside the box.
  const auto rows = rows_of(*dir_ / "j2/notch/evaluations.csv", "cmaes");
  ASSERT_EQ(rows.size(), 96u);
  auto best = rows.front();
  for (const auto& r : rows)
    if (r.second < best.second) best = r;
  EXPECT_NEAR(best.first, 1.0, 0.01) << "u0 of the least robustness";
  EXPECT_NEAR(best.second, (std::abs(0.01 - best.first / 100.0) - 0.005) / 0.005, 1e-3);
  EXPECT_LT(best.second, -0.98);
  ASSERT_EQ(outcome_->falsifies.size(), 2u);
  const auto& f = outcome_->falsifies[0];
  ASSERT_EQ(f.searches, (std::vector<std::string>{"cmaes", "random"}));
  EXPECT_EQ(f.evaluations, (std::vector<std::size_t>{96, 96}));  // the same budget
  EXPECT_EQ(f.worst[0], best.second);
  EXPECT_EQ(rows_of(*dir_ / "j2/notch/evaluations.csv", "random").size(), 96u);
  // largest, DE: max_abs_error = |0.01 − u0/100| + the transient's share, largest at the face
  // u0 = 3 N: 20 mm.
  const auto de = rows_of(*dir_ / "j2/largest/evaluations.csv", "de");
  auto top = de.front();
  for (const auto& r : de)
    if (r.second > top.second) top = r;
  EXPECT_GT(top.first, 2.97);
  EXPECT_NEAR(top.second, 0.02, 0.02 * 0.02);
}

TEST_F(Falsify, WorstStudyRerunsAndTheTableIsTheSameBytesOnOneThreadAndResumed) {
  for (const auto& f : outcome_->falsifies) {
    double overall = f.worst[0];
    for (double w : f.worst)
      overall = f.name == "notch" ? std::min(overall, w) : std::max(overall, w);
    EXPECT_EQ(f.rerun, overall) << f.name;
    EXPECT_TRUE(fs::exists(*dir_ / "j2" / f.name / "worst" / "open_loop.csv"));
    EXPECT_TRUE(fs::exists(*dir_ / "j2" / f.name / "worst" / "figures" / "worst.gp"));
  }
  // `vsclab run worst.toml` accepts it
  const auto r = cli("run " + (*dir_ / "j2/notch/worst.toml").string() + " --out " +
                     (*dir_ / "rerun").string() + " -q --no-plots");
  EXPECT_EQ(r.code, 0) << r.out;
  falsify(*dir_ / "j1", 1);
  for (const char* f : {"notch/evaluations.csv", "largest/evaluations.csv", "falsify.md"})
    EXPECT_EQ(slurp(*dir_ / "j1" / f), slurp(*dir_ / "j2" / f)) << f;
  const std::string before = slurp(*dir_ / "j1/notch/evaluations.csv");
  fs::remove(*dir_ / "j1/notch/evaluations.csv");
  falsify(*dir_ / "j1", 2);  // every batch is in its journal: replayed, the same proposals
  EXPECT_EQ(slurp(*dir_ / "j1/notch/evaluations.csv"), before);
}

struct BadFalsify {
  const char* what;
  const char* from;
  const char* to;
  const char* message;
};

TEST(FalsifySection, BadOnesAreRefusedWithExit2AtTheirLocation) {
  const BadFalsify cases[] = {
      BadFalsify{"unknown_key", "budget = 96\nbatch = 8\nseed = 4\n\n[[falsify]]",
                 "budgets = 160\nbatch = 8\nseed = 4\n\n[[falsify]]", "unknown key \"budgets\""},
      BadFalsify{"unknown_sweep", "sweep = \"box\"\nspecification", "sweep = \"bx\"\nspecification",
                 "sweep = \"bx\" must name a [[sweep]] of the study"},
      BadFalsify{"unknown_metric", "maximize = \"max_abs_error\"", "maximize = \"max_abs_eror\"",
                 "maximize = \"max_abs_eror\" is not a metric"},
      BadFalsify{"unknown_specification", "specification = \"off_reference\"",
                 "specification = \"of_reference\"", "is not a [[specification]] of the study"},
      BadFalsify{"both_objectives", "maximize = \"max_abs_error\"",
                 "maximize = \"max_abs_error\"\nspecification = \"off_reference\"",
                 "give exactly one of maximize"},
      BadFalsify{"outside_the_range", "\"plant.mass_kg\" = { uniform_rel = 0.2 }",
                 "\"plant.mass_kg\" = { uniform = [0.0, 2.0] }",
                 "reaches values the base run \"open_loop\" does not accept"},
      BadFalsify{"unbounded_normal", "\"plant.mass_kg\" = { uniform_rel = 0.2 }",
                 "\"plant.mass_kg\" = { normal_rel = 0.1 }", "has no bounded box"},
      BadFalsify{"unknown_optimizer", "optimizer = \"de\"", "optimizer = \"pso\"",
                 "is not a falsifier"}};
  for (const BadFalsify& b : cases) {
    SCOPED_TRACE(b.what);
    const auto dir = scratch("falsify", std::string("bad_") + b.what);
    std::string text = slurp(kData / "falsify_msd.toml");
    const auto at = text.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.from;
    text.replace(at, std::string(b.from).size(), b.to);
    const auto file = dir / "falsify.toml";
    std::ofstream(file) << text;
    const auto r = cli("falsify " + file.string() + " --out " + (dir / "out").string() + " -q");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex(file.string() + ":[0-9]+:[0-9]+: "))) << r.out;
    EXPECT_NE(r.out.find(b.message), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "out" / "falsify.md"));
    EXPECT_FALSE(fs::exists(dir / "out" / "notch" / "evaluations.csv"));
  }
}

}  // namespace
