#include "outputs/signal_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "outputs/gnuplot.h"

namespace vsclab {
namespace {

using gnuplot::quoted;

/// The legend of the low-passed copy of `sig`.
std::string lowpass_title(const FigureConfig& f, const std::string& run, const std::string& sig) {
  const std::string t = fmt::format("{}, low-pass {} s", sig, f.lowpass_s);
  return f.runs.size() > 1 ? run + ": " + t : t;
}

/// A reference signal ("reference", or "reference_<c>" of channel c): drawn once per panel.
bool is_reference(const std::string& sig) {
  return sig == "reference" || sig.rfind("reference_", 0) == 0;
}

/// The runs of a time figure in colour order: `runs`, then a lower panel's own runs.
std::vector<std::string> colored_runs(const FigureConfig& f) {
  std::vector<std::string> all = f.runs;
  for (const auto& r : f.lower_runs)
    if (std::find(all.begin(), all.end(), r) == all.end()) all.push_back(r);
  return all;
}

/// The colour of a run in every panel of a time figure: its place in colored_runs().
std::size_t run_color(const FigureConfig& f, const std::string& run) {
  const auto all = colored_runs(f);
  return static_cast<std::size_t>(std::find(all.begin(), all.end(), run) - all.begin());
}

/// The number of signals of `sigs` that are not references.
std::size_t non_reference(const std::vector<std::string>& sigs) {
  return static_cast<std::size_t>(std::count_if(
      sigs.begin(), sigs.end(), [](const std::string& s) { return !is_reference(s); }));
}

/// One panel's plot command. With several runs, each run has its colour in every panel and its
/// signals are told apart by the dash type; with one run, each signal has its colour. A
/// reference signal is drawn once, in black, from the first run.
std::string panel_plot(const FigureConfig& f, const std::vector<std::string>& runs,
                       const std::vector<std::string>& sigs) {
  const bool by_run = colored_runs(f).size() > 1;
  std::string p = "plot ";
  bool first = true;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::size_t j = 0;  // the signal's place among the panel's non-reference signals
    for (const auto& sig : sigs) {
      std::string style;
      if (is_reference(sig)) {
        if (r > 0) continue;
        style = "lw 1.5 dt 2 lc rgb '#000000'";
      } else {
        const std::string dt = by_run && j > 0 ? fmt::format(" dt {}", j + 1) : "";
        style = fmt::format("lw 1.2{} lc rgb '{}'", dt,
                            gnuplot::color(by_run ? run_color(f, runs[r]) : j));
        ++j;
      }
      if (!first) p += ", \\\n     ";
      first = false;
      p +=
          fmt::format("{} using (column('t')):(column({})) with lines {} title {}",
                      quoted(runs[r] + ".csv"), quoted(sig), style,
                      quoted(f.runs.size() > 1 && !is_reference(sig) ? runs[r] + ": " + sig : sig));
    }
  }
  return p;
}

/// The low-passed curves of the upper panel, continuing its plot command from colour `c`.
std::string lowpass_curves(const FigureConfig& f, std::size_t c) {
  const std::string data = quoted("figures/" + f.name + ".dat");
  std::string p;
  for (std::size_t r = 0; r < f.runs.size(); ++r)
    for (std::size_t j = 0; j < f.lowpass.size(); ++j, ++c)
      p += fmt::format(", \\\n     {} index {} using 1:{} with lines lw 2 lc rgb '{}' title {}",
                       data, r, j + 2, gnuplot::color(c),
                       quoted(lowpass_title(f, f.runs[r], f.lowpass[j])));
  return p;
}

/// "y_1 = -1.5 y_0" or "y_1 = -1.5 y_0 + 0.2": the default legend of a phase portrait's line.
std::string line_title(const FigureConfig& f) {
  std::string t = fmt::format("{} = {} {}", f.y, f.line->slope, f.x);
  if (f.line->intercept != 0.0) t += fmt::format(" + {}", f.line->intercept);
  return t;
}

}  // namespace

std::vector<double> first_order_lowpass(const std::vector<std::pair<double, double>>& series,
                                        double tau_s) {
  std::vector<double> y;
  y.reserve(series.size());
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (k == 0) {
      y.push_back(series[0].second);
      continue;
    }
    const double a = -std::expm1(-(series[k].first - series[k - 1].first) / tau_s);
    y.push_back(y.back() + a * (series[k - 1].second - y.back()));
  }
  return y;
}

std::string time_script(const FigureConfig& f) {
  std::string s = gnuplot::script_preamble(f.name, "1100,760");
  s += "set datafile separator ','\nset grid\nset key top right\n";
  const bool lower = !f.lower_signals.empty();
  s += "set multiplot\n";
  if (!f.title.empty()) s += fmt::format("set title {}\n", quoted(f.title));
  s += lower ? "set origin 0,0.34\nset size 1,0.66\n" : "set origin 0,0\nset size 1,1\n";
  s += fmt::format("set ylabel {}\n", quoted(f.ylabel.empty() ? "value" : f.ylabel));
  s += lower ? "set format x ''\nunset xlabel\n" : "set xlabel 'time [s]'\n";
  if (!f.xrange.empty()) s += fmt::format("set xrange [{}:{}]\n", f.xrange[0], f.xrange[1]);
  if (!f.yrange.empty()) s += fmt::format("set yrange [{}:{}]\n", f.yrange[0], f.yrange[1]);
  s += panel_plot(f, f.runs, f.signals);
  // The low-passed copies in colours after those of the runs (or of the one run's signals).
  if (!f.lowpass.empty())
    s += lowpass_curves(
        f, colored_runs(f).size() > 1 ? colored_runs(f).size() : non_reference(f.signals));
  s += "\n";
  if (lower) {
    s += "unset title\nset origin 0,0\nset size 1,0.36\n"
         "set format x '%g'\nset xlabel 'time [s]'\nset autoscale y\n";
    s += fmt::format("set ylabel {}\n", quoted(f.lower_ylabel.empty() ? "value" : f.lower_ylabel));
    s += panel_plot(f, f.lower_runs, f.lower_signals) + "\n";
  }
  s += "unset multiplot\n";
  return s;
}

std::string lowpass_data(const FigureConfig& f, const Study& st, const StudyOutcome& outcome) {
  std::string d = fmt::format(
      "# first-order low-pass, tau = {} s; per run (gnuplot index i = run i): t, then each "
      "low-passed signal, comma-separated like the runs' CSVs\n",
      f.lowpass_s);
  for (const auto& run : f.runs) {
    std::size_t i = 0;
    while (st.runs[i].name != run) ++i;  // checked when loaded
    const auto& series = outcome.runs[i].series;
    // Every lowpass signal of a run is captured by the same sink: all or none are there (none
    // when the run failed before its first row); a run without them gets an empty block.
    if (!series.contains(f.lowpass[0])) {
      d += fmt::format("# run {}: not recorded\n\n\n", run);
      continue;
    }
    std::vector<std::vector<double>> filtered;
    d += fmt::format("# run {}: t", run);
    for (const auto& sig : f.lowpass) {
      filtered.push_back(first_order_lowpass(series.at(sig), f.lowpass_s));
      d += "," + sig;
    }
    d += "\n";
    const auto& times = series.at(f.lowpass[0]);
    for (std::size_t k = 0; k < times.size(); ++k) {
      d += fmt::format("{}", times[k].first);
      for (const auto& y : filtered) d += fmt::format(",{}", y[k]);
      d += "\n";
    }
    d += "\n\n";
  }
  return d;
}

std::string phase_script(const FigureConfig& f) {
  std::string s = gnuplot::script_preamble(f.name, "900,760");
  s += "set datafile separator ','\nset grid\nset key top right\n";
  if (!f.title.empty()) s += fmt::format("set title {}\n", quoted(f.title));
  s += fmt::format("set xlabel {}\nset ylabel {}\n", quoted(f.xlabel), quoted(f.ylabel));
  if (!f.xrange.empty()) s += fmt::format("set xrange [{}:{}]\n", f.xrange[0], f.xrange[1]);
  if (!f.yrange.empty()) s += fmt::format("set yrange [{}:{}]\n", f.yrange[0], f.yrange[1]);
  s += "plot ";
  for (std::size_t r = 0; r < f.runs.size(); ++r) {
    if (r) s += ", \\\n     ";
    s += fmt::format("{} using (column({})):(column({})) with lines lw 1.2 lc rgb '{}' title {}",
                     quoted(f.runs[r] + ".csv"), quoted(f.x), quoted(f.y), gnuplot::color(r),
                     quoted(f.runs[r]));
  }
  if (f.line)
    s += fmt::format(", \\\n     ({})*x + ({}) with lines lw 1.5 dt 2 lc rgb '#000000' title {}",
                     f.line->slope, f.line->intercept,
                     quoted(f.line->title.empty() ? line_title(f) : f.line->title));
  return s + "\n";
}

}  // namespace vsclab
