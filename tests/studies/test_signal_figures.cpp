// The figures drawn from recorded signals: kind "phase" (a signal against another, with an
// optional straight line) and the low-passed copies of a time figure (`lowpass`, `lowpass_s`):
// their keys validated at file:line:col, the phase script, and the filtered data against the
// analytic response of a first-order low-pass to a sine.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.h"
#include "loader_support.h"
#include "vsclab/studies/runner.h"

namespace {

using namespace vsclab;
using vsclab_test::at;
using vsclab_test::error_of;
using vsclab_test::load;

namespace fs = std::filesystem;

/// A double integrator under smc1 on σ = x2 + 1.5 x1 whose reference is the sine sin(ω t),
/// ω = 2 rad/s, recorded every step; `figure` is appended.
std::string figure_study(const std::string& figure) {
  return "[study]\nname = \"s\"\n"
         "[defaults]\nt_end_s = 2.0\nstep_s = 1e-4\n"
         "plant = { type = \"double_integrator\", x0 = [1.0, -2.0] }\n"
         "reference = { type = \"sine\", amplitude = 1.0, frequency_hz = 0.3183098861837907 }\n"
         "controller = { type = \"smc1\", K = 2.0, surface = { type = \"linear\", c = [1.5, 1.0] "
         "} }\n"
         "[[run]]\nname = \"r\"\n"
         "[[figure]]\n" +
         figure;
}

using vsclab_test::slurp;

TEST(PhaseFigure, KeysAreValidatedWhereTheyAre) {
  std::string t =
      figure_study("name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\nx = \"y_0\"\ny = \"y_2\"\n");
  EXPECT_NE(
      error_of(t).find(at(t, "\"y_2\"") + ": figure \"p\": y: run \"r\" records no signal \"y_2\""),
      std::string::npos)
      << error_of(t);
  t = figure_study("name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\ny = \"y_1\"\n");
  EXPECT_NE(error_of(t).find("missing required key \"x\""), std::string::npos) << error_of(t);
  t = figure_study("name = \"p\"\nkind = \"phase\"\nruns = []\nx = \"y_0\"\ny = \"y_1\"\n");
  EXPECT_EQ(error_of(t), at(t, "[]") + ": figure \"p\": runs must not be empty");
  t = figure_study(
      "name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\nx = \"y_0\"\ny = \"y_1\"\nline = -1.5\n");
  EXPECT_EQ(error_of(t), at(t, "-1.5\n") +
                             ": figure \"p\": line = -1.5 must be a table { slope = ..., "
                             "intercept = ..., title = ... }");
  t = figure_study(
      "name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\nx = \"y_0\"\ny = \"y_1\"\n"
      "line = { intercept = 0.5 }\n");
  EXPECT_NE(error_of(t).find("figure \"p\", line: missing required key \"slope\""),
            std::string::npos)
      << error_of(t);
  t = figure_study(
      "name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\nx = \"y_0\"\ny = \"y_1\"\n"
      "line = { slope = -1.5, slop = 1.0 }\n");
  EXPECT_NE(error_of(t).find(at(t, "slop = 1.0")), std::string::npos) << error_of(t);
  EXPECT_NE(error_of(t).find("did you mean \"slope\""), std::string::npos) << error_of(t);
  t = figure_study(
      "name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\nx = \"y_0\"\ny = \"y_1\"\n"
      "signals = [\"y_0\"]\n");
  EXPECT_NE(error_of(t).find(at(t, "signals = ")), std::string::npos) << error_of(t);
  t = figure_study("name = \"p\"\nkind = \"phse\"\nruns = [\"r\"]\n");
  EXPECT_EQ(error_of(t), at(t, "\"phse\"") +
                             ": figure \"p\": kind = \"phse\" must be one of: time, phase, "
                             "bode, sweep_map, sweep_box, sweep_grid");
}

TEST(LowpassFigure, KeysAreValidatedWhereTheyAre) {
  const std::string head = "name = \"f\"\nruns = [\"r\"]\nsignals = [\"y_0\"]\n";
  std::string t = figure_study(head + "lowpass = [\"command\"]\n");
  EXPECT_EQ(error_of(t), at(t, "[\"command\"]") +
                             ": figure \"f\": lowpass (the signals to filter) and lowpass_s (the "
                             "filter's time constant) go together; lowpass_s is missing");
  t = figure_study(head + "lowpass_s = 0.05\n");
  EXPECT_EQ(error_of(t), at(t, "0.05") +
                             ": figure \"f\": lowpass (the signals to filter) and lowpass_s (the "
                             "filter's time constant) go together; lowpass is missing");
  t = figure_study(head + "lowpass = [\"comand\"]\nlowpass_s = 0.05\n");
  EXPECT_NE(error_of(t).find(at(t, "[\"comand\"]") +
                             ": figure \"f\": lowpass: run \"r\" records no signal \"comand\" "
                             "(did you mean \"command\"?)"),
            std::string::npos)
      << error_of(t);
  t = figure_study(head + "lowpass = [\"command\"]\nlowpass_s = 0.0\n");
  EXPECT_NE(error_of(t).find(at(t, "0.0\n") + ": figure \"f\": lowpass_s = 0 must be > 0"),
            std::string::npos)
      << error_of(t);
  t = figure_study(head + "lowpass = []\nlowpass_s = 0.05\n");
  EXPECT_EQ(error_of(t), at(t, "[]") + ": figure \"f\": lowpass must name at least one signal");
  EXPECT_EQ(error_of(figure_study(head + "lowpass = [\"command\"]\nlowpass_s = 0.05\n")), "");
}

class SignalFigureOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = fs::temp_directory_path() / ("vsclab_signal_figures_" + std::to_string(::getpid()));
    fs::remove_all(out_);
  }
  void TearDown() override { fs::remove_all(out_); }
  fs::path out_;
};

TEST_F(SignalFigureOutput, PhaseScriptPlotsYAgainstXWithTheLine) {
  const PreparedStudy ps = load(figure_study(
      "name = \"p\"\nkind = \"phase\"\nruns = [\"r\"]\nx = \"y_0\"\ny = \"y_1\"\nxlabel = \"x1\"\n"
      "line = { slope = -1.5, intercept = 0.25 }\n"));
  run_study(ps, out_, {.plots = false, .quiet = true});
  const std::string gp = slurp(out_ / "figures" / "p.gp");
  EXPECT_NE(gp.find("set xlabel 'x1'\nset ylabel 'y_1'\n"), std::string::npos) << gp;
  EXPECT_NE(gp.find("plot 'r.csv' using (column('y_0')):(column('y_1')) with lines"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("(-1.5)*x + (0.25) with lines lw 1.5 dt 2 lc rgb '#000000' title "
                    "'y_1 = -1.5 y_0 + 0.25'"),
            std::string::npos)
      << gp;
  EXPECT_FALSE(fs::exists(out_ / "figures" / "p.dat"));  // it plots the run's CSV
}

TEST_F(SignalFigureOutput, LowpassOfTheSineReferenceIsTheFirstOrderResponse) {
  // y' = (r − y)/τ, y(0) = r(0) = 0, r = sin ω t:
  // y = (sin ω t − ωτ cos ω t + ωτ e^{−t/τ}) / (1 + ω²τ²). The data hold r over each step, an
  // O(h) = 1e-4 difference.
  const double tau = 0.1, w = 2.0;
  const PreparedStudy ps = load(
      figure_study("name = \"f\"\nruns = [\"r\"]\nsignals = [\"y_0\"]\nlowpass = [\"reference_0\", "
                   "\"command\"]\nlowpass_s = 0.1\n"));
  run_study(ps, out_, {.plots = false, .quiet = true});
  std::ifstream in(out_ / "figures" / "f.dat");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# first-order low-pass, tau = 0.1 s", 0), 0u) << line;
  std::getline(in, line);
  EXPECT_EQ(line, "# run r: t,reference_0,command");
  std::size_t n = 0;
  double worst = 0.0;
  while (std::getline(in, line) && !line.empty()) {
    double t = 0, y = 0, u = 0;
    char c1 = 0, c2 = 0;
    std::istringstream(line) >> t >> c1 >> y >> c2 >> u;
    ASSERT_EQ(c1, ',');
    ASSERT_EQ(c2, ',');
    const double exact =
        (std::sin(w * t) - w * tau * std::cos(w * t) + w * tau * std::exp(-t / tau)) /
        (1.0 + w * w * tau * tau);
    worst = std::max(worst, std::fabs(y - exact));
    ++n;
  }
  EXPECT_EQ(n, 20001u);  // every step of 2 s at 1e-4 s
  EXPECT_LT(worst, 2e-4);
  EXPECT_GT(worst, 1e-7);  // the hold is there: not the continuous filter of r
  const std::string gp = slurp(out_ / "figures" / "f.gp");
  EXPECT_NE(gp.find("'figures/f.dat' index 0 using 1:2 with lines lw 2 lc rgb '#d62728' title "
                    "'reference_0, low-pass 0.1 s', \\\n     'figures/f.dat' index 0 using 1:3"),
            std::string::npos)
      << gp;
}

/// The lines of `text` that contain `what`.
std::vector<std::string> lines_with(const std::string& text, const std::string& what) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(what) != std::string::npos) out.push_back(line);
  return out;
}

TEST_F(SignalFigureOutput, ARunKeepsItsColourInEveryPanelAndTheReferenceIsDrawnOnce) {
  // Runs a (the file's run "r" renamed by the helper's text) and b, two signals per panel.
  std::string text = figure_study(
      "name = \"f\"\nruns = [\"a\", \"b\"]\nsignals = [\"y_0\", \"reference_0\"]\n"
      "lower_signals = [\"command\", \"y_measured_0\"]\n"
      "[[run]]\nname = \"b\"\nt_end_s = 0.01\n");
  text.replace(text.find("name = \"r\""), 10, "name = \"a\"\nt_end_s = 0.01");
  run_study(load(text), out_, {.plots = false, .quiet = true});
  const std::string gp = slurp(out_ / "figures" / "f.gp");
  const auto references = lines_with(gp, "(column('reference_0'))");
  ASSERT_EQ(references.size(), 1u) << gp;  // once, not once per run
  EXPECT_NE(references[0].find("'a.csv'"), std::string::npos) << references[0];
  EXPECT_NE(references[0].find("lc rgb '#000000' title 'reference_0'"), std::string::npos)
      << references[0];
  // Every curve of run a in the first colour, of run b in the second, in both panels; within
  // a panel a run's second signal is dashed.
  const std::pair<const char*, const char*> runs[] = {{"'a.csv'", "#1f77b4"},
                                                      {"'b.csv'", "#d62728"}};
  for (const auto& [csv, colour] : runs) {
    std::size_t n = 0;
    for (const auto& line : lines_with(gp, csv)) {
      if (line.find("'reference_0'") != std::string::npos) continue;
      EXPECT_NE(line.find(std::string("lc rgb '") + colour + "'"), std::string::npos) << line;
      ++n;
    }
    EXPECT_EQ(n, 3u) << gp;  // y_0 above, command and y_measured_0 below
  }
  EXPECT_EQ(lines_with(gp, "(column('y_measured_0')) with lines lw 1.2 dt 2 lc rgb").size(), 2u)
      << gp;
}

}  // namespace
