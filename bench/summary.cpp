#include "summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vsclab::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

/// 2.36e-07 s → "236 ns".
std::string si_time(double s) {
  if (!std::isfinite(s)) return "n/a";
  if (s < 1e-6) return fmt::format("{:.1f} ns", s * 1e9);
  if (s < 1e-3) return fmt::format("{:.2f} µs", s * 1e6);
  if (s < 1.0) return fmt::format("{:.2f} ms", s * 1e3);
  return fmt::format("{:.3f} s", s);
}

}  // namespace

SummaryReporter::SummaryReporter(std::unique_ptr<benchmark::BenchmarkReporter> display,
                                 std::ostream& summary)
    : display_(std::move(display)), out_(summary) {}

bool SummaryReporter::ReportContext(const Context& context) {
  return display_->ReportContext(context);
}

void SummaryReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& r : runs) {
    if (r.error_occurred) continue;
    const std::string name = r.run_name.function_name;
    if (!cases_.count(name)) order_.push_back(name);
    Case& c = cases_[name];
    std::map<std::string, double> values;
    for (const auto& [key, counter] : r.counters) values[key] = counter.value;
    values["real_time_s"] = r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
    if (r.run_type == Run::RT_Aggregate) {
      if (r.aggregate_name == "median") c.median = values;
    } else {
      c.runs.push_back(std::move(values));
    }
  }
  display_->ReportRuns(runs);
}

double SummaryReporter::median(const std::string& bench, const std::string& name) const {
  const auto it = cases_.find(bench);
  if (it == cases_.end()) return kNaN;
  if (const auto m = it->second.median.find(name); m != it->second.median.end()) return m->second;
  std::vector<double> v;
  for (const auto& r : it->second.runs)
    if (const auto m = r.find(name); m != r.end()) v.push_back(m->second);
  return median_of(v);
}

void SummaryReporter::Finalize() {
  display_->Finalize();
  if (cases_.empty()) return;
  out_ << "\n== vsclab benchmark summary (medians) ==\n";
  write_abstraction_cost();
  write_allocations();
  write_recorders();
  write_scaling();
  if (cases_.count("study/paper"))
    out_ << fmt::format("study/paper: {} for {:g} runs without sink ({} / step)\n",
                        si_time(median("study/paper", "real_time_s")),
                        median("study/paper", "runs"),
                        si_time(median("study/paper", "time_per_step")));
  out_.flush();
}

void SummaryReporter::write_abstraction_cost() {
  auto& o = out_;
  const double fw = median("framework/test2", "time_per_step"),
               fu = median("fused/test2", "time_per_step");
  if (std::isfinite(fw) || std::isfinite(fu))
    o << fmt::format(
        "abstraction cost, Test 2: framework {} / step, fused {} / step, ratio {:.3f} (target <= "
        "1.3)\n",
        si_time(fw), si_time(fu), fw / fu);
  if (const double r = median("ratio/test2", "ratio"); std::isfinite(r))
    o << fmt::format(
        "  interleaved (ratio/test2): ratio {:.3f}, framework {} / step, fused {} / step\n", r,
        si_time(median("ratio/test2", "framework_time_per_step")),
        si_time(median("ratio/test2", "fused_time_per_step")));
}

void SummaryReporter::write_allocations() {
  auto& o = out_;
  int alloc_cases = 0;
  double worst = 0.0, worst_loop = 0.0, worst_off = 0.0;
  std::vector<std::string> nonzero;
  for (const auto& name : order_) {
    if (!starts_with(name, "allocs/")) continue;
    ++alloc_cases;
    const double a = median(name, "allocs_per_step"), l = median(name, "loop_allocs_per_step");
    const double off = median(name, "allocs_per_step_no_window_records");
    worst = std::max(worst, a), worst_loop = std::max(worst_loop, l),
    worst_off = std::max(worst_off, off);
    if (a != 0.0 || l != 0.0)
      nonzero.push_back(fmt::format(
          "    {}: allocs_per_step {:.3g}, loop_allocs {:g}, without window records {:.3g}", name,
          a, median(name, "loop_allocs"), off));
  }
  if (alloc_cases > 0) {
    o << fmt::format(
        "allocations per step, {} loops x steppers: max allocs_per_step {:.3g}, max "
        "loop_allocs_per_step "
        "{:.3g}, max without window records {:.3g}\n",
        alloc_cases, worst, worst_loop, worst_off);
    for (const auto& line : nonzero) o << line << "\n";
  }
}

void SummaryReporter::write_recorders() {
  auto& o = out_;
  for (const auto& name : order_)
    if (starts_with(name, "recorder/test2/"))
      o << fmt::format(
          "{}: {} / step, row overhead {} / row, {:.1f} MB/s of CSV, sink share {:.0f} %\n", name,
          si_time(median(name, "time_per_step")), si_time(median(name, "row_overhead")),
          median(name, "bytes_per_second") / 1e6, 100.0 * median(name, "sink_share"));
  if (cases_.count("recorder/csv_row"))
    o << fmt::format("recorder/csv_row: {} / row, {:.1f} MB/s\n",
                     si_time(median("recorder/csv_row", "real_time_s")),
                     median("recorder/csv_row", "bytes_per_second") / 1e6);
}

void SummaryReporter::write_scaling() {
  auto& o = out_;
  // Scaling: the cost per simulated second c(h) = a + b / h, fitted by least squares: b is the
  // marginal cost of a step, a · run_s the fixed cost of a run (setup and the end-of-run spectrum).
  std::vector<double> inv_h, cost;
  double run_s = kNaN;
  std::vector<std::pair<double, std::string>>
      ladder;  // by decreasing h (the run order may be shuffled)
  for (const auto& name : order_)
    if (starts_with(name, "scaling/")) ladder.emplace_back(median(name, "h"), name);
  std::sort(ladder.rbegin(), ladder.rend());
  for (const auto& [h, name] : ladder) {
    if (inv_h.empty())
      o << "scaling (cost per simulated second; proportional to 1/h up to a fixed cost per run):\n";
    const double c = median(name, "time_per_sim_s");
    run_s = median(name, "run_s");
    inv_h.push_back(1.0 / h), cost.push_back(c);
    o << fmt::format("  h = {:<8g} {:>10} / simulated s, {} / step\n", h, si_time(c),
                     si_time(median(name, "time_per_step")));
  }
  if (inv_h.size() >= 2) {
    const double n = static_cast<double>(inv_h.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < inv_h.size(); ++i)
      sx += inv_h[i], sy += cost[i], sxx += inv_h[i] * inv_h[i], sxy += inv_h[i] * cost[i];
    const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
    double worst = 0.0;
    for (std::size_t i = 0; i < inv_h.size(); ++i)
      worst = std::max(worst, std::fabs(a + b * inv_h[i] - cost[i]) / cost[i]);
    o << fmt::format(
        "  fit c = a + b/h: marginal cost b = {} / step, fixed cost a = {} per {:g} s run, worst "
        "residual {:.1f} %\n",
        si_time(b), si_time(a * run_s), run_s, 100.0 * worst);
  }
}

std::unique_ptr<benchmark::BenchmarkReporter> make_display_reporter(const std::string& format,
                                                                    bool color, bool tabular) {
  if (format == "json") return std::make_unique<benchmark::JSONReporter>();
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  if (format == "csv") return std::make_unique<benchmark::CSVReporter>();
#pragma GCC diagnostic pop
  int opts = benchmark::ConsoleReporter::OO_None;
  if (color) opts |= benchmark::ConsoleReporter::OO_Color;
  if (tabular) opts |= benchmark::ConsoleReporter::OO_Tabular;
  return std::make_unique<benchmark::ConsoleReporter>(
      static_cast<benchmark::ConsoleReporter::OutputOptions>(opts));
}

}  // namespace vsclab::bench
