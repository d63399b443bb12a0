#include "analyze/analysis_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <variant>

#include "analyze/nearest_orbit.h"
#include "outputs/gnuplot.h"
#include "study/run_key.h"
#include "vsclab/studies/output_files.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;
using gnuplot::quoted;
using cd = std::complex<double>;

/// The simulated frequency a prediction is compared with: σ's crossings, else σ's spectral
/// line (never a metric of another signal).
double simulated_frequency(const SimulatedChattering& s) {
  return s.sigma.crossings >= 2 ? s.sigma.frequency_hz : s.sigma_line_hz;
}

/// A number for a gnuplot data file: NaN for none (gnuplot skips it).
std::string dat(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "NaN"; }

/// The harmonic-balance solution nearest the simulated frequency (size() when none).
std::size_t nearest_solution(const RunAnalysis& r) {
  const auto& hb = r.predictions->harmonic_balance;
  const double f = simulated_frequency(r.simulated);
  if (!std::isfinite(f) || f <= 0.0) return 0;  // no simulated frequency: the first, if any
  return nearest_orbit(hb, f, [](const analysis::Oscillation& o) { return o.frequency_hz; });
}

/// The half-width of the Nyquist box: 2.5 |W| at the orbit the run shows, or at the LPRS orbit,
/// or, without either, at the middle of the band searched.
double nyquist_radius(const RunAnalysis& r, const std::vector<double>& omega) {
  const analysis::Predictions& p = *r.predictions;
  const std::size_t i = nearest_solution(r);
  double w = omega[omega.size() / 2];
  if (i < p.harmonic_balance.size())
    w = p.harmonic_balance[i].omega_rad_s;
  else if (!p.lprs.empty())
    w = p.lprs.front().omega_rad_s;
  return 2.5 * std::abs(p.linear.W(w));
}

/// The frequencies at which −1/N is drawn when N depends on ω: each solution's (the middle of
/// the band without one); empty when N does not depend on ω (one locus).
std::vector<double> locus_frequencies(const RunAnalysis& r, double omega_mid) {
  const analysis::Predictions& p = *r.predictions;
  const auto& N = p.describing_function.N;
  std::vector<double> out;
  if (std::abs(N(1.0, omega_mid) - N(1.0, 10.0 * omega_mid)) <= 1e-12 * std::abs(N(1.0, omega_mid)))
    return out;
  for (const auto& o : p.harmonic_balance) out.push_back(o.omega_rad_s);
  if (out.empty()) out.push_back(omega_mid);
  return out;
}

/// The data blocks and plot clauses of a Nyquist figure, built together so that gnuplot's
/// `index` numbers match.
struct Blocks {
  std::string data, plot;
  int count = 0;
  void add(const std::string& block, const std::string& clause) {
    data += block + "\n\n";
    plot += (count ? ", \\\n     " : "plot ") + clause;
    ++count;
  }
  std::string ref(const std::string& name) const {
    return fmt::format("{} index {}", quoted("figures/" + name + ".dat"), count);
  }
};

std::string nyquist_locus_block(const DescribingFunction& df, double omega, double R,
                                const analysis::HarmonicBalanceOptions& o) {
  std::string b = fmt::format("# -1/N(a, omega = {} rad/s): a re im\n", omega);
  const double decades = std::log10(o.a_max / o.a_min);
  const int n = static_cast<int>(25 * decades);
  for (int k = 0; k <= n; ++k) {
    const double a = o.a_min * std::pow(10.0, decades * k / n);
    const cd m = -1.0 / df.N(a, omega);
    if (std::abs(m) < 10.0 * R) b += fmt::format("{} {} {}\n", a, m.real(), m.imag());
  }
  return b;
}

/// The points of W strictly between w0 and w1 where the curve moves more than R/100 between them
/// (a lightly damped mode turns W round a circle within one step of the grid), bisected in log ω
/// up to 2^12 points per step; nothing while both ends are far outside the box.
void nyquist_refined(const analysis::LinearPart& lp, double w0, double w1, double R, int depth,
                     std::string& out) {
  const cd v0 = lp.W(w0), v1 = lp.W(w1);
  if (depth >= 12 || std::abs(v1 - v0) <= R / 100.0 ||
      std::min(std::abs(v0), std::abs(v1)) > 10.0 * R)
    return;
  const double wm = std::sqrt(w0 * w1);
  const cd vm = lp.W(wm);
  nyquist_refined(lp, w0, wm, R, depth + 1, out);
  out += fmt::format("{} {} {}\n", wm, vm.real(), vm.imag());
  nyquist_refined(lp, wm, w1, R, depth + 1, out);
}

void write_nyquist(const fs::path& out, const RunAnalysis& r,
                   const analysis::HarmonicBalanceOptions& o, bool have_gnuplot,
                   std::vector<std::string>& produced) {
  const analysis::Predictions& p = *r.predictions;
  const std::vector<double> omega = analysis::log_grid(analysis::resolved(o.band, p.linear));
  const double R = nyquist_radius(r, omega);
  const std::string name = "nyquist_" + r.name;
  Blocks b;
  std::string w = "# W(jw) with the hold's delay: omega_rad_s re im\n";
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (k) nyquist_refined(p.linear, omega[k - 1], omega[k], R, 0, w);
    const cd v = p.linear.W(omega[k]);
    w += fmt::format("{} {} {}\n", omega[k], v.real(), v.imag());
  }
  b.add(w, b.ref(name) + " using 2:3 with lines lw 1.5 lc rgb '#1f77b4' title 'W(jw)'");
  const std::vector<double> loci = locus_frequencies(r, omega[omega.size() / 2]);
  const std::vector<double> at = loci.empty() ? std::vector<double>{omega[0]} : loci;
  for (std::size_t k = 0; k < at.size(); ++k) {
    const std::string title =
        loci.empty() ? "-1/N(a)" : fmt::format("-1/N(a, w = {:.4g} rad/s)", at[k]);
    b.add(nyquist_locus_block(p.describing_function, at[k], R, o),
          b.ref(name) + fmt::format(" using 2:3 with lines lw 1.5 dt 2 lc rgb '{}' title {}",
                                    gnuplot::color(1 + k), quoted(title)));
  }
  int outside = 0;
  if (!p.harmonic_balance.empty()) {
    std::string s = "# harmonic-balance solutions: re im label\n";
    for (const auto& h : p.harmonic_balance) {
      const cd v = p.linear.W(h.omega_rad_s);
      outside += std::abs(v.real()) > R || std::abs(v.imag()) > R;
      s += fmt::format("{} {} \"{:.4g} Hz, a = {:.4g}{}{}\"\n", v.real(), v.imag(), h.frequency_hz,
                       h.sigma_amplitude, h.stable ? "" : ", unstable",
                       h.filtering.passes ? "" : ", check fails");
    }
    const std::string title = outside
                                  ? fmt::format("harmonic balance ({} outside the box)", outside)
                                  : std::string("harmonic balance");
    b.add(s, b.ref(name) + " using 1:2 with points pt 7 ps 1.6 lc rgb '#000000' title " +
                 quoted(title) + ", \\\n     " + b.ref(name) +
                 " using 1:2:3 with labels left offset 1,1 notitle");
  }
  if (!p.lprs.empty()) {
    std::string s = "# W(j Omega) at the LPRS orbits: re im label\n";
    for (const auto& l : p.lprs) {
      const cd v = p.linear.W(l.omega_rad_s);
      s += fmt::format("{} {} \"LPRS {:.4g} Hz, a = {:.4g}\"\n", v.real(), v.imag(), l.frequency_hz,
                       l.sigma_amplitude);
    }
    b.add(s, b.ref(name) + " using 1:2 with points pt 9 ps 1.6 lc rgb '#d62728' title " +
                 "'W(j Omega), Omega the LPRS frequency', \\\n     " + b.ref(name) +
                 " using 1:2:3 with labels right offset -1,-1 notitle");
  }
  write_file_atomic(out / "figures" / (name + ".dat"), b.data);
  std::string s = gnuplot::script_preamble(name, "900,860");
  s += fmt::format("set title {}\n",
                   quoted(fmt::format("Nyquist: {} ({}, {}); W(jw) from the command to sigma",
                                      r.name, r.controller, p.describing_function.name)));
  s += "set grid\nset size ratio -1\nset key top left box opaque\n";
  s += "set xlabel 'Re'\nset ylabel 'Im'\nset zeroaxis lt -1 lw 0.5\n";
  s += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", -R, R, -R, R);
  gnuplot::write_script(out, name, s + b.plot + "\n", have_gnuplot, produced);
}

/// The predictions and simulation of one run of a sweep figure, at the swept value x.
struct PredictedPoint {
  double x = NAN;
  double hb_f = NAN, lprs_f = NAN, sim_f = NAN;
  double hb_a = NAN, lprs_a = NAN, sim_a = NAN;
  bool hb_believed = false;  ///< its filtering check passes, it is stable and within bounds
};

PredictedPoint sweep_point(double x, const RunAnalysis& r) {
  const analysis::Predictions& p = *r.predictions;
  PredictedPoint s{.x = x};
  const std::size_t i = nearest_solution(r);
  if (i < p.harmonic_balance.size()) {
    const analysis::Oscillation& o = p.harmonic_balance[i];
    s.hb_f = o.frequency_hz, s.hb_a = o.sigma_amplitude;
    s.hb_believed =
        o.filtering.passes && o.stable && !reaches_saturation(p.linear, o.plant_input_amplitude);
  }
  if (!p.lprs.empty()) s.lprs_f = p.lprs[0].frequency_hz, s.lprs_a = p.lprs[0].sigma_amplitude;
  if (r.simulated.ok && r.simulated.sigma.crossings >= 2)
    s.sim_f = r.simulated.sigma.frequency_hz, s.sim_a = r.simulated.sigma.amplitude;
  return s;
}

/// The swept key's value in run `rc` as a number (NaN when it is not one).
double swept_value(const RunConfig& rc, const std::string& key) {
  const ParamValue* v = loader::effective_value(rc, key);
  if (!v) return NAN;
  if (const auto* d = std::get_if<double>(v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(v)) return static_cast<double>(*i);
  return NAN;
}

/// Per base of `sc`, its analysed runs (the base and its cases) as points sorted by x.
std::vector<std::vector<PredictedPoint>> sweep_points(
    const PreparedStudy& ps, const SweepConfig& sc,
    const std::map<std::string, const RunAnalysis*>& a) {
  std::vector<std::vector<PredictedPoint>> out(sc.bases.size());
  auto add = [&](std::size_t b, const RunConfig& rc) {
    const auto it = a.find(rc.name);
    const double x = swept_value(rc, sc.keys[0]);
    if (it != a.end() && it->second->predictions && std::isfinite(x))
      out[b].push_back(sweep_point(x, *it->second));
  };
  for (std::size_t b = 0; b < sc.bases.size(); ++b)
    for (const auto& rc : ps.study.runs)
      if (rc.name == sc.bases[b]) add(b, rc);
  for (std::size_t c = 0; c < sc.runs.size(); ++c) add(sc.case_base[c], ps.study.runs[sc.runs[c]]);
  for (auto& v : out)
    std::sort(v.begin(), v.end(),
              [](const PredictedPoint& l, const PredictedPoint& r) { return l.x < r.x; });
  return out;
}

/// The plot command of one panel: per base, the predictions as lines and the simulation as
/// points; `col` is the first column of the panel's three (HB, LPRS, simulated).
std::string sweep_panel(const std::string& name, const SweepConfig& sc,
                        const std::vector<std::vector<PredictedPoint>>& pts, int col,
                        bool frequency) {
  const std::string d = quoted("figures/" + name + ".dat");
  std::string p;
  auto clause = [&](const std::string& c) { p += (p.empty() ? "plot " : ", \\\n     ") + c; };
  for (std::size_t b = 0; b < sc.bases.size(); ++b) {
    const char* lc = gnuplot::color(b);
    auto any = [&](double PredictedPoint::*m) {
      return std::any_of(pts[b].begin(), pts[b].end(),
                         [m](const PredictedPoint& s) { return std::isfinite(s.*m); });
    };
    // Column 8: the harmonic balance is believed (filled marker) or a check fails (open).
    if (any(frequency ? &PredictedPoint::hb_f : &PredictedPoint::hb_a))
      clause(
          fmt::format("{} index {} using 1:{}:(column(8) > 0 ? 7 : 6) with linespoints lw 1.5 "
                      "pt variable ps 0.9 lc rgb '{}' title {}",
                      d, b, col, lc, quoted(sc.bases[b])));
    if (any(frequency ? &PredictedPoint::lprs_f : &PredictedPoint::lprs_a))
      clause(fmt::format("{} index {} using 1:{} with lines lw 1.5 dt 2 lc rgb '{}' notitle", d, b,
                         col + 1, lc));
    clause(fmt::format("{} index {} using 1:{} with points pt 13 ps 1.4 lc rgb '{}' notitle", d, b,
                       col + 2, lc));
  }
  return p + "\n";
}

void write_sweep_figure(const fs::path& out, const PreparedStudy& ps, const SweepConfig& sc,
                        const std::map<std::string, const RunAnalysis*>& a, bool have_gnuplot,
                        std::vector<std::string>& produced) {
  const auto pts = sweep_points(ps, sc, a);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& v : pts)
    for (const auto& s : v) lo = std::min(lo, s.x), hi = std::max(hi, s.x);
  if (!(lo <= hi)) return;  // no analysed run in the sweep
  const std::string name = "predicted_" + sc.name;
  std::string data =
      "# per base (gnuplot index i = base i): x hb_f lprs_f sim_f [Hz] hb_a lprs_a sim_a "
      "[sigma] hb_believed\n";
  for (std::size_t b = 0; b < sc.bases.size(); ++b) {
    data += fmt::format("# base {}\n", sc.bases[b]);
    for (const auto& s : pts[b])
      data +=
          fmt::format("{} {} {} {} {} {} {} {}\n", s.x, dat(s.hb_f), dat(s.lprs_f), dat(s.sim_f),
                      dat(s.hb_a), dat(s.lprs_a), dat(s.sim_a), s.hb_believed ? 1 : 0);
    data += "\n\n";
  }
  write_file_atomic(out / "figures" / (name + ".dat"), data);
  std::string s = gnuplot::script_preamble(name, "1100,900");
  // Both panels share the margins, so that their x axes line up beside the upper one's key.
  s += "set grid\nset logscale y\nset key outside right top\n"
       "set lmargin at screen 0.1\nset rmargin at screen 0.74\n";
  if (lo > 0.0 && hi >= 10.0 * lo) s += "set logscale x\n";
  s += fmt::format("set xrange [{}:{}]\n", lo / (lo > 0 ? 1.15 : 1.0), hi * 1.15);
  s += "set multiplot\n";
  s += fmt::format(
      "set title {}\n",
      quoted(fmt::format("sweep {}: chattering predicted (lines) against simulated (diamonds)",
                         sc.name)));
  s += "set origin 0,0.5\nset size 1,0.5\nset ylabel 'chattering frequency [Hz]'\n"
       "set format x ''\nunset xlabel\n";
  s += sweep_panel(name, sc, pts, 2, true);
  s += "unset title\nset key off\nset origin 0,0\nset size 1,0.5\n"
       "set ylabel 'amplitude of sigma (half peak-to-peak)'\n";
  s += fmt::format(
      "set format x '%g'\nset xlabel {}\n",
      quoted(sc.keys[0] + "   (solid: harmonic balance, open marker: a check fails; dashed: "
                          "LPRS; diamonds: simulated)"));
  s += sweep_panel(name, sc, pts, 5, false);
  gnuplot::write_script(out, name, s + "unset multiplot\n", have_gnuplot, produced);
}

/// long_run: the deviation from each relay orbit on its long run (relay_long_run.h) against the
/// time, one curve per analysed run and orbit; none without long runs.
void write_long_run_figure(const fs::path& out, const std::vector<RunAnalysis>& runs,
                           bool have_gnuplot, std::vector<std::string>& produced) {
  std::string data = "# per orbit (gnuplot index i): t [s] deviation |x - x*|/|x*|\n";
  std::vector<std::string> titles;
  for (const auto& r : runs) {
    if (!r.predictions) continue;
    for (const auto& o : r.predictions->lprs) {
      if (!o.long_run) continue;
      titles.push_back(
          fmt::format("{} {:.4g} Hz, rho = {:.6f}", r.name, o.frequency_hz, o.spectral_radius));
      data += "# " + titles.back() + "\n";
      for (std::size_t k = 0; k < o.long_run->trace_t_s.size(); ++k)
        data += fmt::format("{} {}\n", o.long_run->trace_t_s[k], o.long_run->trace_deviation[k]);
      data += "\n\n";
    }
  }
  if (titles.empty()) return;
  const std::string name = "long_run";
  write_file_atomic(out / "figures" / (name + ".dat"), data);
  std::string s = gnuplot::script_preamble(name, "1100,650");
  s += "set grid\nset logscale y\nset key outside right top\nset xlabel 't [s]'\n"
       "set ylabel 'deviation from the orbit on the section, |x - x*| / |x*|'\n";
  s += fmt::format("set title {}\n",
                   quoted("Long runs of the relay loop with the delay (switching not locked to "
                          "samples) from each LPRS orbit perturbed by 1e-3"));
  s += "plot ";
  for (std::size_t i = 0; i < titles.size(); ++i)
    s += fmt::format("{}{} index {} using 1:2 with lines lw 2 title {}", i ? ", \\\n     " : "",
                     quoted("figures/" + name + ".dat"), i, gnuplot::quoted(titles[i]));
  gnuplot::write_script(out, name, s + "\n", have_gnuplot, produced);
}

}  // namespace

std::vector<std::string> write_analysis_figures(const fs::path& out, const PreparedStudy& ps,
                                                const std::vector<RunAnalysis>& runs,
                                                const AnalysisConfig& config, bool plot) {
  std::vector<std::string> produced;
  fs::create_directories(out / "figures");
  const bool have_gnuplot = plot && gnuplot::available();
  if (plot && !have_gnuplot)
    fmt::print(stderr,
               "vsclab: warning: gnuplot not found on PATH; analysis figure scripts "
               "written to {} but no PNG made\n",
               (out / "figures").string());
  std::map<std::string, const RunAnalysis*> by_name;
  for (const auto& r : runs) by_name[r.name] = &r;
  for (const auto& rc : ps.study.runs) {
    const auto it = by_name.find(rc.name);
    if (rc.sweep.empty() && it != by_name.end() && it->second->predictions)
      write_nyquist(out, *it->second, config.options.balance, have_gnuplot, produced);
  }
  for (const auto& sc : ps.study.sweeps)
    if (sc.keys.size() == 1) write_sweep_figure(out, ps, sc, by_name, have_gnuplot, produced);
  write_long_run_figure(out, runs, have_gnuplot, produced);
  return produced;
}

}  // namespace vsclab
