#include "vsclab/studies/figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>

#include "outputs/gnuplot.h"
#include "outputs/signal_figures.h"
#include "outputs/sweep_grid_figure.h"
#include "study/metric_set.h"
#include "vsclab/core/error.h"
#include "vsclab/core/linearize.h"
#include "vsclab/studies/output_files.h"
#include "vsclab/studies/report.h"
#include "vsclab/studies/sweep_table.h"

namespace vsclab {
namespace {

using gnuplot::quoted;

std::string bode_script(const FigureConfig& f, const std::vector<std::string>& labels) {
  std::string s = gnuplot::script_preamble(f.name, "1000,760");
  s += "set grid xtics mxtics ytics\nset logscale x\nset format x '%.0e'\nset key bottom left\n";
  s += fmt::format("set xrange [{}:{}]\n", f.omega_min_rad_s, f.omega_max_rad_s);
  s += "set multiplot\n";
  if (!f.title.empty()) s += fmt::format("set title {}\n", quoted(f.title));
  s += "set origin 0,0.45\nset size 1,0.55\nset ylabel 'magnitude [dB]'\nunset xlabel\n";
  const std::string data = quoted("figures/" + f.name + ".dat");
  auto plot = [&](int offset) {
    std::string p = "plot ";
    for (std::size_t c = 0; c < labels.size(); ++c) {
      if (c) p += ", \\\n     ";
      p += fmt::format("{} using 1:{} with lines lw 1.5 lc rgb '{}' title {}", data,
                       2 + 2 * c + offset, gnuplot::color(c), quoted(labels[c]));
    }
    return p + "\n";
  };
  s += plot(0);
  s += "unset title\nset origin 0,0\nset size 1,0.45\n"
       "set ylabel 'phase [deg]'\nset xlabel 'frequency [rad/s]'\n";
  s += plot(1);
  s += "unset multiplot\n";
  return s;
}

/// The cases of a sweep at one x value of a sweep figure, for one base run.
struct SweepPoint {
  std::vector<double> values;  ///< the finite values of the metric over the ok cases, sorted
  std::size_t failures = 0;    ///< the cases that failed
};

/// Per base run, the points of a sweep figure by x value (a sweep_box has one, x = 0).
using SweepGroups = std::vector<std::map<double, SweepPoint>>;

SweepGroups gather_sweep_values(const FigureConfig& f, const SweepConfig& sc,
                                const StudyOutcome& outcome) {
  const bool map = f.kind == "sweep_map";
  std::size_t xk = 0;
  if (map)
    while (sc.keys[xk] != f.x) ++xk;
  SweepGroups groups(sc.bases.size());
  // A box for every base, as the box figure's x axis lists every base.
  if (!map)
    for (auto& g : groups) g.try_emplace(0.0);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) {
    const double x = map ? std::strtod(sc.values[c][xk].c_str(), nullptr) * f.x_scale : 0.0;
    const RunResult& r = outcome.runs[sc.runs[c]].result;
    SweepPoint& p = groups[sc.case_base[c]][x];
    if (!r.ok) {
      ++p.failures;
      continue;
    }
    const double y = r.metrics.value(f.y);
    if (std::isfinite(y)) p.values.push_back(y);
  }
  for (auto& g : groups)
    for (auto& [x, p] : g) std::sort(p.values.begin(), p.values.end());
  return groups;
}

/// What a sweep figure writes after the preamble: figures/<name>.dat and the rest of its script.
struct GnuplotFiles {
  std::string data, script;
};

/// The lines every sweep figure's script starts with: size, grid, title and y axis.
std::string sweep_script_preamble(const FigureConfig& f, const MetricDescription& mi) {
  const std::string ylabel = f.ylabel.empty() ? fmt::format("{} {}", f.y, mi.unit) : f.ylabel;
  std::string s = gnuplot::script_preamble(f.name, "1000,650");
  s += "set grid\n";
  if (f.logscale_y) s += "set logscale y\n";
  return s + fmt::format("set title {}\nset ylabel {}\n",
                         quoted(f.title.empty() ? f.name : f.title), quoted(ylabel));
}

/// sweep_map: per base, a gnuplot data block of x, median, p5, p95, n_ok and failures; the
/// script draws each base's 5–95 % band and its median against x.
GnuplotFiles sweep_map_files(const FigureConfig& f, const SweepConfig& sc,
                             const SweepGroups& groups) {
  const std::string d = quoted("figures/" + f.name + ".dat");
  GnuplotFiles g;
  g.data = "# per base (gnuplot index i = base i): x median p5 p95 n_ok failures\n";
  g.script = fmt::format("set xlabel {}\nset key outside right top\n", quoted(f.xlabel));
  std::string plot = "plot ";
  for (std::size_t b = 0; b < sc.bases.size(); ++b) {
    g.data += fmt::format("# base {}\n", sc.bases[b]);
    for (const auto& [x, p] : groups[b]) {
      const auto& v = p.values;
      g.data += fmt::format("{} {} {} {} {} {}\n", x, quantile(v, 0.5), quantile(v, 0.05),
                            quantile(v, 0.95), v.size(), p.failures);
    }
    g.data += "\n\n";
    const char* col = gnuplot::color(b);
    if (b) plot += ", \\\n     ";
    plot += fmt::format(
        "{} index {} using 1:3:4 with filledcurves fs transparent solid 0.15 noborder lc rgb '{}' "
        "notitle, {} index {} using 1:2 with linespoints lw 1.5 pt 7 ps 0.6 lc rgb '{}' title {}",
        d, b, col, d, b, col, quoted(sc.bases[b]));
  }
  g.script += plot + "\n";
  return g;
}

/// sweep_box: a row per base of p5, p25, median, p75, p95, n_ok and failures; the script draws
/// one candlestick per base.
GnuplotFiles sweep_box_files(const FigureConfig& f, const SweepConfig& sc,
                             const SweepGroups& groups) {
  const std::string d = quoted("figures/" + f.name + ".dat");
  GnuplotFiles g;
  g.data = "# i p5 p25 median p75 p95 n_ok failures base\n";
  g.script = "set key off\nset boxwidth 0.5\nset style fill solid 0.25\n";
  g.script +=
      fmt::format("set xrange [0.4:{}]\nset xtics (", static_cast<double>(sc.bases.size()) + 0.6);
  for (std::size_t b = 0; b < sc.bases.size(); ++b) {
    const SweepPoint& p = groups[b].at(0.0);
    const auto& v = p.values;
    g.data += fmt::format("{} {} {} {} {} {} {} {} {}\n", b + 1, quantile(v, 0.05),
                          quantile(v, 0.25), quantile(v, 0.5), quantile(v, 0.75), quantile(v, 0.95),
                          v.size(), p.failures, sc.bases[b]);
    g.script += fmt::format("{}{} {}", b ? ", " : "", quoted(sc.bases[b]), b + 1);
  }
  g.script += ")\nset xtics rotate by -30\n";
  g.script += "set xlabel 'boxes: 25-75 %, whiskers: 5-95 %, line: median'\n";
  g.script += fmt::format(
      "plot {} using 1:3:2:6:5 with candlesticks whiskerbars lw 1.5 lc rgb '{}', \\\n"
      "     {} using 1:4:4:4:4 with candlesticks lw 2 lc rgb '#000000'\n",
      d, gnuplot::color(0), d);
  return g;
}

}  // namespace

std::vector<std::array<double, 3>> bode_data(const ClosedLoop& loop,
                                             const std::vector<std::string>& blocks,
                                             double omega_min, double omega_max, int points) {
  StateSpace ss;
  bool first = true;
  for (const auto& b : blocks) {
    const ContinuousBlock* block = nullptr;
    if (b == "actuator")
      block = loop.actuator.get();
    else if (b.rfind("filter", 0) == 0) {
      const std::size_t i = std::stoul(b.substr(6));
      if (i >= 1 && i <= loop.filters.size()) block = loop.filters[i - 1].get();
    }
    if (!block) throw ConfigError("bode: no block \"" + b + "\" in the loop");
    StateSpace one = linearize(*block);
    ss = first ? one : series(ss, one);
    first = false;
  }
  std::vector<std::array<double, 3>> rows;
  double prev_phase = 0.0, unwrap = 0.0;
  for (int k = 0; k < points; ++k) {
    const double w =
        omega_min * std::pow(omega_max / omega_min, static_cast<double>(k) / (points - 1));
    const std::complex<double> g = frequency_response(ss, w);
    double phase = std::arg(g) * 180.0 / std::numbers::pi;
    if (k > 0) {
      while (phase + unwrap - prev_phase > 180.0) unwrap -= 360.0;
      while (phase + unwrap - prev_phase < -180.0) unwrap += 360.0;
    }
    phase += unwrap;
    prev_phase = phase;
    rows.push_back({w, 20.0 * std::log10(std::abs(g)), phase});
  }
  return rows;
}

std::vector<std::string> write_convergence_figures(const PreparedStudy& ps,
                                                   const StudyOutcome& outcome,
                                                   const std::filesystem::path& out, bool plot) {
  std::vector<std::string> produced;
  const bool have_gnuplot = plot && gnuplot::available();
  for (const auto& c : ps.study.report.convergence) {
    if (c.figure.empty()) continue;
    const std::filesystem::path dir = out / "figures";
    std::filesystem::create_directories(dir);
    const auto rows = convergence_rows(ps, outcome, c);
    std::string data = "# step_s max_abs_diff rms_diff metric\n";
    for (const auto& w : rows)
      if (w.ok) data += fmt::format("{} {} {} {}\n", w.step_s, w.max_diff, w.rms_diff, w.metric);
    write_file_atomic(dir / (c.figure + ".dat"), data);
    std::string s = gnuplot::script_preamble(c.figure, "900,650");
    s += "set logscale xy\nset grid\nset key bottom right box opaque\n"
         "set format x '%.0e'\nset format y '%.0e'\n";
    s += fmt::format("set title {}\nset xlabel 'step h [s]'\nset ylabel {}\n",
                     quoted(c.title.empty() ? c.figure : c.title),
                     quoted(c.reference.empty() ? c.metric : "error"));
    const std::string d = quoted("figures/" + c.figure + ".dat");
    s += "plot ";
    if (!c.reference.empty())
      s += fmt::format("{} using 1:2 with linespoints lw 1.5 title {}, ", d,
                       quoted("max |" + c.signal + " - reference|"));
    s += fmt::format("{} using 1:4 with linespoints lw 1.5 title {}\n", d,
                     quoted("metric " + c.metric));
    write_file_atomic(dir / (c.figure + ".gp"), s);
    if (have_gnuplot && gnuplot::run(out, "figures/" + c.figure + ".gp"))
      produced.push_back("figures/" + c.figure + ".png");
  }
  return produced;
}

std::vector<std::string> write_sweep_figures(const PreparedStudy& ps, const StudyOutcome& outcome,
                                             const std::filesystem::path& out, bool plot) {
  std::vector<std::string> produced;
  const Study& st = ps.study;
  const bool have_gnuplot = plot && gnuplot::available();
  for (const auto& f : st.figures) {
    if (f.kind != "sweep_map" && f.kind != "sweep_box" && f.kind != "sweep_grid") continue;
    const SweepConfig* sc = nullptr;
    for (const auto& s : st.sweeps)
      if (s.name == f.sweep) sc = &s;
    std::filesystem::create_directories(out / "figures");
    if (f.kind == "sweep_grid") {
      const GridFigureFiles files = sweep_grid_files(f, ps, *sc, outcome);
      write_file_atomic(out / "figures" / (f.name + ".dat"), files.data);
      gnuplot::write_script(out, f.name,
                            gnuplot::script_preamble(f.name, "1000,760") + "set title " +
                                quoted(f.title.empty() ? f.name : f.title) + "\n" + files.script,
                            have_gnuplot, produced);
      continue;
    }
    const MetricSet known(ps, sc->runs);
    const MetricDescription& mi = *known.find(f.y);  // checked when loaded
    const SweepGroups groups = gather_sweep_values(f, *sc, outcome);
    const GnuplotFiles files =
        f.kind == "sweep_map" ? sweep_map_files(f, *sc, groups) : sweep_box_files(f, *sc, groups);
    write_file_atomic(out / "figures" / (f.name + ".dat"), files.data);
    gnuplot::write_script(out, f.name, sweep_script_preamble(f, mi) + files.script, have_gnuplot,
                          produced);
  }
  return produced;
}

std::vector<std::string> write_figures(const PreparedStudy& ps, const StudyOutcome& outcome,
                                       const std::filesystem::path& out, bool plot) {
  std::vector<std::string> produced;
  if (ps.study.figures.empty()) return produced;
  const std::filesystem::path dir = out / "figures";
  std::filesystem::create_directories(dir);
  const bool have_gnuplot = plot && gnuplot::available();
  if (plot && !have_gnuplot)
    fmt::print(stderr,
               "vsclab: warning: gnuplot not found on PATH; "
               "figure scripts written to {} but no PNG made\n",
               dir.string());
  for (const auto& f : ps.study.figures) {
    std::string script;
    if (f.kind == "bode") {
      std::size_t ri = 0;
      while (ps.study.runs[ri].name != f.run) ++ri;
      const ClosedLoop& loop = ps.simulators[ri].loop();
      std::vector<std::vector<std::array<double, 3>>> curves;
      std::vector<std::string> labels = f.labels;
      for (std::size_t c = 0; c < f.curves.size(); ++c) {
        curves.push_back(bode_data(loop, f.curves[c], f.omega_min_rad_s, f.omega_max_rad_s, 400));
        if (labels.size() <= c) {
          std::string l;
          for (const auto& b : f.curves[c]) l += (l.empty() ? "" : " x ") + b;
          labels.push_back(l);
        }
      }
      std::string data = "# omega_rad_s";
      for (const auto& l : labels) data += fmt::format(" | {}: mag_dB phase_deg", l);
      data += "\n";
      for (std::size_t k = 0; k < curves[0].size(); ++k) {
        data += fmt::format("{}", curves[0][k][0]);
        for (const auto& c : curves) data += fmt::format(" {} {}", c[k][1], c[k][2]);
        data += "\n";
      }
      write_file_atomic(dir / (f.name + ".dat"), data);
      script = bode_script(f, labels);
    } else if (f.kind == "time") {
      if (!f.lowpass.empty())
        write_file_atomic(dir / (f.name + ".dat"), lowpass_data(f, ps.study, outcome));
      script = time_script(f);
    } else if (f.kind == "phase") {
      script = phase_script(f);
    } else {
      continue;  // sweep figures need the results: write_sweep_figures
    }
    gnuplot::write_script(out, f.name, script, have_gnuplot, produced);
  }
  return produced;
}

}  // namespace vsclab
