#include "outputs/sweep_grid_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <vector>

#include "certify/specification.h"
#include "outputs/gnuplot.h"
#include "study/metric_set.h"
#include "vsclab/studies/sweep_table.h"

namespace vsclab {
namespace {

using gnuplot::quoted;

/// One cell of a sweep_grid: the cases of the base at one (x, y) grid point.
struct GridCell {
  double x = 0.0, y = 0.0;               ///< the scaled key values at its centre
  double x_low = 0.0, x_high = 0.0;      ///< its extent: half-way to the neighbouring values,
  double y_low = 0.0, y_high = 0.0;      ///< and as far again at the ends
  double z = 0.0;                        ///< the statistic of the finite values (NaN: none)
  std::size_t finite = 0, failures = 0;  ///< cases with a finite value; cases that failed
  std::size_t violations = 0;            ///< cases that violate the specification
};

/// The sorted distinct scaled values of grid key `key` over the cases of the base `base`.
std::vector<double> axis_values(const SweepConfig& sc, std::size_t key, std::size_t base,
                                double scale) {
  std::vector<double> v;
  for (std::size_t c = 0; c < sc.runs.size(); ++c)
    if (sc.case_base[c] == base)
      v.push_back(std::strtod(sc.values[c][key].c_str(), nullptr) * scale);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

/// The cell edges of sorted values: half-way between neighbours, and as far again at the ends.
std::vector<double> edges(const std::vector<double>& v) {
  std::vector<double> e(v.size() + 1);
  for (std::size_t i = 1; i < v.size(); ++i) e[i] = 0.5 * (v[i - 1] + v[i]);
  e.front() = v.front() - (e[1] - v.front());
  e.back() = v.back() + (v.back() - e[v.size() - 1]);
  return e;
}

double statistic(const std::string& name, std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  if (name == "max") return values.back();
  if (name == "min") return values.front();
  if (name == "median") return quantile(values, 0.5);
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::size_t key_index(const SweepConfig& sc, const std::string& key) {
  return static_cast<std::size_t>(std::find(sc.keys.begin(), sc.keys.end(), key) - sc.keys.begin());
}

std::string cell_row(const GridCell& c) {
  return fmt::format("{} {} {} {} {} {} {} {} {} {}\n", c.x, c.y, c.x_low, c.x_high, c.y_low,
                     c.y_high, c.z, c.finite, c.failures, c.violations);
}

/// Colour-bar tics at 1, 2 and 5 per decade of [lo, hi] (a log scale labels only decades).
std::string log_tics(double lo, double hi) {
  if (!(lo > 0.0) || !(hi >= lo) || !std::isfinite(hi)) return "";
  std::string t;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= std::ceil(std::log10(hi)); ++e)
    for (const double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, e);
      if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12))
        t += fmt::format("{}'{:g}' {:g}", t.empty() ? "" : ", ", v, v);
    }
  return t.empty() ? "" : "set cbtics (" + t + ")\n";
}

/// The cells of `f` on `sc`, row-major over y then x; `nx` receives the number of x values.
std::vector<GridCell> grid_cells(const FigureConfig& f, const SweepConfig& sc,
                                 const Specification* spec, const StudyOutcome& outcome,
                                 std::size_t& nx) {
  const std::size_t base = static_cast<std::size_t>(
      std::find(sc.bases.begin(), sc.bases.end(), f.base) - sc.bases.begin());
  const std::size_t kx = key_index(sc, f.x), ky = key_index(sc, f.y);
  const std::vector<double> xs = axis_values(sc, kx, base, f.x_scale);
  const std::vector<double> ys = axis_values(sc, ky, base, f.y_scale);
  const std::vector<double> ex = edges(xs), ey = edges(ys);
  nx = xs.size();
  std::vector<GridCell> cells(xs.size() * ys.size());
  std::vector<std::vector<double>> values(cells.size());
  for (std::size_t j = 0; j < ys.size(); ++j)
    for (std::size_t i = 0; i < xs.size(); ++i) {
      GridCell& c = cells[j * nx + i];
      c.x = xs[i];
      c.y = ys[j];
      c.x_low = ex[i];
      c.x_high = ex[i + 1];
      c.y_low = ey[j];
      c.y_high = ey[j + 1];
    }
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    if (sc.case_base[c] != base) continue;
    const double x = std::strtod(sc.values[c][kx].c_str(), nullptr) * f.x_scale;
    const double y = std::strtod(sc.values[c][ky].c_str(), nullptr) * f.y_scale;
    const auto i = static_cast<std::size_t>(std::lower_bound(xs.begin(), xs.end(), x) - xs.begin());
    const auto j = static_cast<std::size_t>(std::lower_bound(ys.begin(), ys.end(), y) - ys.begin());
    GridCell& cell = cells[j * nx + i];
    const RunResult& r = outcome.runs[sc.runs[c]].result;
    if (spec && spec_robustness(*spec, r) < 0.0) ++cell.violations;
    if (!r.ok) {
      ++cell.failures;
      continue;
    }
    const double z = r.metrics.value(f.z);
    if (std::isfinite(z)) {
      values[j * nx + i].push_back(z);
      ++cell.finite;
    }
  }
  for (std::size_t k = 0; k < cells.size(); ++k) cells[k].z = statistic(f.statistic, values[k]);
  return cells;
}

/// The border of the region meeting the specification, as "x y dx dy" lines: a unit segment
/// wherever a cell that meets it touches one that does not (`count` of them).
std::string border_segments(const std::vector<GridCell>& cells, std::size_t nx,
                            std::size_t& count) {
  const std::size_t ny = cells.size() / nx;
  const auto pass = [&](std::size_t i, std::size_t j) { return cells[j * nx + i].violations == 0; };
  std::string border;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const GridCell& c = cells[j * nx + i];
      if (i + 1 < nx && pass(i, j) != pass(i + 1, j)) {
        border += fmt::format("{} {} 0 {}\n", c.x_high, c.y_low, c.y_high - c.y_low);
        ++count;
      }
      if (j + 1 < ny && pass(i, j) != pass(i, j + 1)) {
        border += fmt::format("{} {} {} 0\n", c.x_low, c.y_high, c.x_high - c.x_low);
        ++count;
      }
    }
  return border;
}

}  // namespace

GridFigureFiles sweep_grid_files(const FigureConfig& f, const PreparedStudy& ps,
                                 const SweepConfig& sc, const StudyOutcome& outcome) {
  const Specification* spec = nullptr;  // the name was checked when loaded
  for (const auto& s : ps.study.specifications)
    if (s.name == f.specification) spec = &s;
  std::size_t nx = 0;
  const std::vector<GridCell> cells = grid_cells(f, sc, spec, outcome, nx);
  const MetricSet known(ps, sc.runs);
  const MetricDescription& mi = *known.find(f.z);  // checked when loaded

  GridFigureFiles g;
  const std::string columns =
      "x y x_low x_high y_low y_high z cases_finite cases_failed cases_violating";
  g.data = fmt::format("# sweep {}, base {}: {} of {} over each cell's cases\n", sc.name, f.base,
                       f.statistic, f.z);
  g.data += "# index 0, every cell: " + columns + "\n";
  std::string violating, border;
  std::size_t n_violating = 0, n_border = 0, n_failed = 0;
  for (const auto& c : cells) {
    g.data += cell_row(c);
    if (c.violations) {
      violating += cell_row(c);
      ++n_violating;
    }
    if (c.failures) ++n_failed;
  }
  if (spec) border = border_segments(cells, nx, n_border);
  g.data += "\n\n# index 1, the cells where a case violates the specification: " + columns + "\n" +
            violating;
  g.data +=
      "\n\n# index 2, the border of the region meeting the specification: x y dx dy\n" + border;

  const std::string d = quoted("figures/" + f.name + ".dat");
  const std::string zlabel = f.zlabel.empty() ? fmt::format("{} of {} {} over each cell's cases",
                                                            f.statistic, f.z, mi.unit)
                                              : f.zlabel;
  g.script = fmt::format("set xlabel {}\nset ylabel {}\nset cblabel {}\n", quoted(f.xlabel),
                         quoted(f.ylabel), quoted(zlabel));
  g.script += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", cells.front().x_low,
                          cells.back().x_high, cells.front().y_low, cells.back().y_high);
  g.script += "set tics out\nset key outside below\nset bmargin 7\n";
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min;
  for (const auto& c : cells)
    if (std::isfinite(c.z) && (!f.logscale_z || c.z > 0.0)) {
      z_min = std::min(z_min, c.z);
      z_max = std::max(z_max, c.z);
    }
  if (!f.zrange.empty()) {
    z_min = f.zrange[0];
    z_max = f.zrange[1];
    g.script += fmt::format("set cbrange [{}:{}]\n", z_min, z_max);
  }
  if (f.logscale_z) g.script += "set logscale cb\n" + log_tics(z_min, z_max);
  g.script += "set palette defined (0 '#fff7bc', 0.35 '#fec44f', 0.65 '#ec7014', 1 '#8c2d04')\n";
  std::string plot = fmt::format(
      "plot {} index 0 using 1:2:3:4:5:6:7 with boxxyerror fs solid 1.0 noborder lc palette "
      "notitle",
      d);
  if (spec && n_violating)
    plot += fmt::format(
        ", \\\n     {} index 1 using 1:2:3:4:5:6 with boxxyerror fs transparent pattern 4 noborder "
        "lc rgb '#000000' title {}",
        d, quoted(fmt::format("a case violates {} ({})", spec->name, spec_text(*spec))));
  if (spec && n_border)
    plot += fmt::format(
        ", \\\n     {} index 2 using 1:2:3:4 with vectors nohead lw 3 lc rgb '#1f78b4' title {}", d,
        quoted(fmt::format("border of the region where every case meets {}", spec->name)));
  if (n_failed)
    plot += fmt::format(
        ", \\\n     {} index 0 using 1:($9 > 0 ? $2 : NaN) with points pt 2 ps 1.2 lc rgb "
        "'#000000' "
        "title 'a case failed'",
        d);
  g.script += plot + "\n";
  return g;
}

}  // namespace vsclab
