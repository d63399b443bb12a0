// The sweep_grid figure (outputs/sweep_grid_figure.h), a metric over two grid keys of a sweep
// with a specification's pass/fail region: its keys validated at file:line:col, and its data
// against the sweep's own table. Every cell's statistic, case counts and violations are
// recomputed here from sweep_<name>.csv (written by other code) with the specification's bound
// applied directly, and the border segments from that pass/fail grid.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.h"
#include "dat_support.h"
#include "loader_support.h"
#include "vsclab/studies/runner.h"

namespace {

using namespace vsclab;
using vsclab_test::at;
using vsclab_test::error_of;
using vsclab_test::slurp;

namespace fs = std::filesystem;

constexpr double kBound = 0.2;  ///< the specification: max_abs_error ≤ kBound

/// A double integrator under smc1 tracking a sine, two bases (two surfaces), a grid of the
/// switching gain K and the sine's amplitude, 2 random boundary layers per grid point; `figure`
/// is the [[figure]] table's body.
std::string grid_study(const std::string& figure) {
  return "[study]\nname = \"g\"\nseed = 3\n"
         "[defaults]\nt_end_s = 2.0\nstep_s = 1e-3\nt_eval_start_s = 1.0\n"
         "plant = { type = \"double_integrator\", x0 = [0.0, 0.0] }\n"
         "reference = { type = \"sine\", amplitude = 1.0, frequency_hz = 0.5 }\n"
         "[[run]]\nname = \"fast\"\n"
         "controller = { type = \"smc1\", K = 2.0, surface = { type = \"linear\", c = [4.0, 1.0] "
         "} }\n"
         "[[run]]\nname = \"slow\"\n"
         "controller = { type = \"smc1\", K = 2.0, surface = { type = \"linear\", c = [1.0, 1.0] "
         "} }\n"
         "[[sweep]]\nname = \"grid\"\nbases = [\"fast\", \"slow\"]\ndraws = 2\nsignals = false\n"
         "allow_failures = true\nstats = [\"max_abs_error\"]\n"
         "[sweep.grid]\n\"controller.K\" = [1.0, 2.0, 4.0, 8.0]\n"
         "\"reference.amplitude\" = [0.5, 1.0, 2.0]\n"
         "[sweep.random]\n\"controller.phi\" = { uniform = [0.0, 0.3] }\n"
         "[[sweep]]\nname = \"other\"\nbase = \"fast\"\nsignals = false\n"
         "[sweep.grid]\n\"controller.K\" = [1.0, 2.0]\n\"reference.amplitude\" = [1.0, 2.0]\n"
         "[[sweep]]\nname = \"single\"\nbase = \"fast\"\nsignals = false\n"
         "[sweep.grid]\n\"controller.K\" = [1.0, 2.0]\n\"reference.amplitude\" = [1.0]\n"
         "[[specification]]\nname = \"tight\"\nsweeps = [\"grid\"]\n"
         "require = [{ metric = \"max_abs_error\", max = 0.2 }]\n"
         "[report]\nmetrics = [\"max_abs_error\"]\n"
         "[[figure]]\n" +
         figure;
}

const std::string kGood =
    "name = \"map\"\nkind = \"sweep_grid\"\nsweep = \"grid\"\nbase = \"slow\"\n"
    "x = \"controller.K\"\ny = \"reference.amplitude\"\ny_scale = 10.0\nz = \"max_abs_error\"\n"
    "specification = \"tight\"\n";

TEST(SweepGridFigure, KeysAreValidatedWhereTheyAre) {
  EXPECT_EQ(error_of(grid_study(kGood)), "");
  const auto with = [](const std::string& from, const std::string& to) {
    std::string f = kGood;
    const auto p = f.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    f.replace(p, from.size(), to);
    return grid_study(f);
  };
  std::string t = with("x = \"controller.K\"", "x = \"controller.phi\"");
  EXPECT_EQ(error_of(t), at(t, "\"controller.phi\"\ny") +
                             ": figure \"map\": x = \"controller.phi\" is a random key of sweep "
                             "\"grid\"; a sweep_grid's axes are grid keys: controller.K, "
                             "reference.amplitude");
  t = with("y = \"reference.amplitude\"", "y = \"controller.K\"");
  EXPECT_EQ(error_of(t), at(t, "\"controller.K\"\ny_scale") +
                             ": figure \"map\": x and y are the same key \"controller.K\"; a "
                             "sweep_grid needs two");
  t = with("y = \"reference.amplitude\"", "y = \"plant.x0\"");
  EXPECT_NE(error_of(t).find(at(t, "\"plant.x0\"") + ": figure \"map\": y = \"plant.x0\" is not "
                                                     "a key of sweep \"grid\"; its keys: "),
            std::string::npos)
      << error_of(t);
  t = with("base = \"slow\"", "base = \"slo\"");
  EXPECT_EQ(error_of(t), at(t, "\"slo\"") +
                             ": figure \"map\": base = \"slo\" is not a base of sweep \"grid\"; "
                             "its bases: fast, slow");
  t = with("base = \"slow\"\n", "");
  EXPECT_NE(error_of(t).find("figure \"map\": missing required key \"base\""), std::string::npos)
      << error_of(t);
  t = with("z = \"max_abs_error\"", "z = \"max_abs_eror\"");
  EXPECT_NE(error_of(t).find(at(t, "\"max_abs_eror\"") + ": figure \"map\": z = \"max_abs_eror\" "
                                                         "is not a metric"),
            std::string::npos)
      << error_of(t);
  t = with("specification = \"tight\"", "specification = \"tigth\"");
  EXPECT_EQ(error_of(t), at(t, "\"tigth\"") +
                             ": figure \"map\": specification = \"tigth\" is not a "
                             "[[specification]] of the study (did you mean \"tight\"?); "
                             "specifications: tight");
  t = with("y_scale = 10.0", "y_scale = -1.0");
  EXPECT_NE(error_of(t).find(at(t, "-1.0")), std::string::npos) << error_of(t);
  t = with("z = \"max_abs_error\"", "z = \"max_abs_error\"\nstatistic = \"p99\"");
  EXPECT_EQ(error_of(t), at(t, "\"p99\"") +
                             ": figure \"map\": statistic = \"p99\" must be one of: max, min, "
                             "median, mean");
  t = with("z = \"max_abs_error\"",
           "z = \"max_abs_error\"\nlogscale_z = true\nzrange = [0.0, 1.0]");
  EXPECT_EQ(error_of(t), at(t, "[0.0, 1.0]") +
                             ": figure \"map\": zrange = [0, 1] must be > 0 with logscale_z = "
                             "true");
  t = with("z = \"max_abs_error\"", "z = \"max_abs_error\"\nzrnage = [1.0, 2.0]");
  EXPECT_NE(error_of(t).find(at(t, "zrnage")), std::string::npos) << error_of(t);
  EXPECT_NE(error_of(t).find("did you mean \"zrange\""), std::string::npos) << error_of(t);
  // The specification is checked on "grid" only.
  t = with("sweep = \"grid\"\nbase = \"slow\"", "sweep = \"other\"") + "zlabel = \"z\"\n";
  EXPECT_EQ(error_of(t), at(t, "\"tight\"\nzlabel") +
                             ": figure \"map\": specification \"tight\" is not checked on "
                             "sweep \"other\" (its sweeps: grid)");
  // "single" has a single amplitude.
  t = with("sweep = \"grid\"\nbase = \"slow\"", "sweep = \"single\"");
  EXPECT_EQ(error_of(t), at(t, "\"reference.amplitude\"\ny_scale") +
                             ": figure \"map\": y = \"reference.amplitude\" takes 1 value(s) in "
                             "sweep \"single\"; a sweep_grid's axis needs at least 2");
}

/// The rows of a CSV file as maps from its header's names.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::istringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::istringstream r(line);
    for (const auto& name : header) std::getline(r, row[name], ',');
    rows.push_back(row);
  }
  return rows;
}

/// The numeric rows of gnuplot block `index` of a data file.
std::vector<std::vector<double>> data_block(const std::string& text, int index) {
  std::vector<std::vector<double>> rows;
  for (const auto& fields : vsclab_test::dat_block(text, index)) {
    rows.emplace_back();
    for (const auto& f : fields) rows.back().push_back(std::strtod(f.c_str(), nullptr));
  }
  return rows;
}

/// The oracle of a cell: the max_abs_error of its cases and how many exceed the bound.
struct Cell {
  std::vector<double> z;
  int violations = 0;
};

/// Per (K, amplitude) of base "slow", its cell from the sweep table (all 12).
void read_cells(const fs::path& table, std::map<std::pair<double, double>, Cell>& expected) {
  for (const auto& row : read_csv(table)) {
    if (row.at("base") != "slow") continue;
    ASSERT_EQ(row.at("status"), "ok");
    const double z = std::stod(row.at("max_abs_error"));
    Cell& c = expected[{std::stod(row.at("controller.K")),
                        10.0 * std::stod(row.at("reference.amplitude"))}];
    c.z.push_back(z);
    c.violations += z > kBound;
  }
  ASSERT_EQ(expected.size(), 12u);
}

TEST(SweepGridFigure, CellsBordersAndScriptFollowTheSweepTable) {
  const fs::path out =
      fs::temp_directory_path() / ("vsclab_sweep_grid_" + std::to_string(getpid()));
  fs::remove_all(out);
  RunOptions o;
  o.plots = false;
  o.quiet = true;
  o.threads = 2;
  const PreparedStudy ps = vsclab_test::load(grid_study(kGood + "statistic = \"max\"\n"));
  run_study(ps, out, o);

  std::map<std::pair<double, double>, Cell> expected;
  ASSERT_NO_FATAL_FAILURE(read_cells(out / "sweep_grid.csv", expected));
  std::set<bool> passes;
  for (const auto& [k, c] : expected) passes.insert(c.violations == 0);
  ASSERT_EQ(passes.size(), 2u) << "the bound must split the cells for the test to mean anything";

  const std::string dat = slurp(out / "figures" / "map.dat");
  const auto cells = data_block(dat, 0);
  ASSERT_EQ(cells.size(), 12u);
  // The grid's values, and its cell edges: half-way between neighbours, as far again at the ends.
  const std::vector<double> ks{1.0, 2.0, 4.0, 8.0}, as{5.0, 10.0, 20.0};
  const std::vector<double> kx{0.5, 1.5, 3.0, 6.0, 10.0}, ay{2.5, 7.5, 15.0, 25.0};
  for (std::size_t n = 0; n < cells.size(); ++n) {
    const auto& r = cells[n];
    ASSERT_EQ(r.size(), 10u);
    // Row-major over y then x.
    EXPECT_EQ(r[0], ks[n % 4]);
    EXPECT_EQ(r[1], as[n / 4]);
    EXPECT_DOUBLE_EQ(r[2], kx[n % 4]);
    EXPECT_DOUBLE_EQ(r[3], kx[n % 4 + 1]);
    EXPECT_DOUBLE_EQ(r[4], ay[n / 4]);
    EXPECT_DOUBLE_EQ(r[5], ay[n / 4 + 1]);
    const Cell& c = expected.at({r[0], r[1]});
    EXPECT_EQ(r[6], *std::max_element(c.z.begin(), c.z.end()));
    EXPECT_EQ(r[7], 2.0);  // finite cases
    EXPECT_EQ(r[8], 0.0);  // failed cases
    EXPECT_EQ(r[9], c.violations);
  }
  std::size_t violating = 0;
  for (const auto& [k, c] : expected) violating += c.violations > 0;
  EXPECT_EQ(data_block(dat, 1).size(), violating);

  // The border: one unit segment per pair of neighbouring cells of different status.
  std::set<std::vector<double>> border;
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 4; ++i) {
      const bool p = expected.at({ks[i], as[j]}).violations == 0;
      if (i + 1 < 4 && p != (expected.at({ks[i + 1], as[j]}).violations == 0))
        border.insert({kx[i + 1], ay[j], 0.0, ay[j + 1] - ay[j]});
      if (j + 1 < 3 && p != (expected.at({ks[i], as[j + 1]}).violations == 0))
        border.insert({kx[i], ay[j + 1], kx[i + 1] - kx[i], 0.0});
    }
  ASSERT_FALSE(border.empty());
  const auto segments = data_block(dat, 2);
  EXPECT_EQ(std::set<std::vector<double>>(segments.begin(), segments.end()), border);
  EXPECT_EQ(segments.size(), border.size());

  const std::string gp = slurp(out / "figures" / "map.gp");
  EXPECT_NE(gp.find("index 1 using 1:2:3:4:5:6 with boxxyerror fs transparent pattern"),
            std::string::npos)
      << gp;
  EXPECT_NE(gp.find("index 2 using 1:2:3:4 with vectors nohead"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set xrange [0.5:10]\nset yrange [2.5:25]"), std::string::npos) << gp;
  EXPECT_EQ(gp.find("a case failed"), std::string::npos) << gp;
  fs::remove_all(out);
}

TEST(SweepGridFigure, StatisticsReduceEachCellsCases) {
  const fs::path out =
      fs::temp_directory_path() / ("vsclab_sweep_grid_s_" + std::to_string(getpid()));
  for (const std::string stat : {"min", "median", "mean"}) {
    fs::remove_all(out);
    RunOptions o;
    o.plots = false;
    o.quiet = true;
    run_study(vsclab_test::load(grid_study(kGood + "statistic = \"" + stat + "\"\n")), out, o);
    std::map<std::pair<double, double>, std::vector<double>> z;
    for (const auto& row : read_csv(out / "sweep_grid.csv"))
      if (row.at("base") == "slow")
        z[{std::stod(row.at("controller.K")), 10.0 * std::stod(row.at("reference.amplitude"))}]
            .push_back(std::stod(row.at("max_abs_error")));
    ASSERT_EQ(z.size(), 12u) << stat;
    const auto cells = data_block(slurp(out / "figures" / "map.dat"), 0);
    ASSERT_EQ(cells.size(), 12u) << stat << ": one row per cell of the 4 x 3 grid";
    for (const auto& r : cells) {
      const auto& v = z.at({r[0], r[1]});
      ASSERT_EQ(v.size(), 2u);
      const double want = stat == "min" ? std::min(v[0], v[1]) : 0.5 * (v[0] + v[1]);
      EXPECT_DOUBLE_EQ(r[6], want) << stat;  // the median of two is their mean
    }
  }
  fs::remove_all(out);
}

}  // namespace
