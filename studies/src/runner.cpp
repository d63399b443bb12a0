#include "vsclab/studies/runner.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <nlohmann/json.hpp>

#include "vsclab/core/csv_writer.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/figures.h"
#include "vsclab/studies/report.h"

namespace vsclab {
namespace {

using json = nlohmann::ordered_json;

/// Passes rows to the CSV file and keeps (t, value) of some signals in memory.
class CaptureSink final : public SignalSink {
 public:
  CaptureSink(SignalSink& next, const std::set<std::string>& signals,
              std::map<std::string, std::vector<std::pair<double, double>>>& into)
      : next_(next), signals_(signals), into_(into) {}
  void begin(const std::vector<std::string>& columns) override {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (signals_.count(columns[i])) cols_.emplace_back(i, &into_[columns[i]]);
    next_.begin(columns);
  }
  void row(ConstSpan v) override {
    for (auto& [i, series] : cols_) series->emplace_back(v[0], v[i]);
    next_.row(v);
  }
  void end() override { next_.end(); }
  void abort() override { next_.abort(); }

 private:
  SignalSink& next_;
  const std::set<std::string>& signals_;
  std::map<std::string, std::vector<std::pair<double, double>>>& into_;
  std::vector<std::pair<std::size_t, std::vector<std::pair<double, double>>*>> cols_;
};

json to_json(const ParamValue& v) {
  struct V {
    json operator()(double d) const { return std::isfinite(d) ? json(d) : json(d > 0 ? "inf" : d < 0 ? "-inf" : "nan"); }
    json operator()(std::int64_t i) const { return json(i); }
    json operator()(bool b) const { return json(b); }
    json operator()(const std::string& s) const { return json(s); }
    json operator()(const std::vector<double>& xs) const {
      json a = json::array();
      for (double x : xs) a.push_back((*this)(x));
      return a;
    }
  };
  return std::visit(V{}, v);
}

json params_json(const ParamMap& m) {
  json o = json::object();
  for (const auto& [k, v] : m) o[k] = to_json(v);
  return o;
}

json component_json(const ComponentConfig& c) { return json{{"type", c.type}, {"params", params_json(c.effective)}}; }

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

}  // namespace

std::string best_case(const PreparedStudy& ps, const StudyOutcome& outcome, const SweepConfig& sc) {
  if (sc.select.empty()) return {};
  const MetricInfo* info = nullptr;
  for (const auto& m : metric_infos())
    if (sc.select == m.name) info = &m;
  std::string best;
  double best_v = std::numeric_limits<double>::infinity();
  for (std::size_t i : sc.runs) {
    const RunResult& r = outcome.runs[i].result;
    const double v = r.metrics.*(info->member);
    if (r.ok && std::isfinite(v) && v < best_v) best_v = v, best = ps.study.runs[i].name;  // ties: the first case
  }
  return best;
}

bool StudyOutcome::all_ok() const {
  for (const auto& r : runs)
    if (!r.result.ok && !r.failure_allowed) return false;
  return true;
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path part = path;
  part += ".part";
  {
    std::ofstream os(part, std::ios::binary);
    os << content;
    if (!os) throw std::runtime_error(fmt::format("cannot write {}", part.string()));
  }
  std::filesystem::rename(part, path);
}

StudyOutcome run_study(const PreparedStudy& ps, const std::filesystem::path& out, const RunOptions& opt) {
  const Study& st = ps.study;
  std::filesystem::create_directories(out);
  // An old summary or report must not pass for this run's while it is being produced.
  for (const std::string& stale : {std::string("summary.json"), st.report.file}) std::filesystem::remove(out / stale);

  StudyOutcome outcome;
  json runs = json::array();
  std::map<std::string, std::set<std::string>> capture;  // run → signals compared with a reference
  for (const auto& c : st.report.convergence)
    if (!c.reference.empty()) {
      capture[c.reference].insert(c.signal);
      for (const auto& r : c.runs) capture[r].insert(c.signal);
    }
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    if (opt.cancel && opt.cancel->load()) {
      outcome.interrupted = true;
      break;
    }
    const RunConfig& rc = st.runs[i];
    const Simulator& sim = ps.simulators[i];
    const std::string csv_name = rc.name + ".csv";
    CsvWriter csv(out / csv_name);
    std::map<std::string, std::vector<std::pair<double, double>>> series;
    static const std::set<std::string> kNone;
    const auto cap = capture.find(rc.name);
    CaptureSink tee(csv, cap == capture.end() ? kNone : cap->second, series);
    const auto t0 = std::chrono::steady_clock::now();
    RunResult r = sim.run(cap == capture.end() ? static_cast<SignalSink*>(&csv) : &tee, opt.cancel);
    if (r.interrupted) {  // the CSV removed itself; nothing of this run is kept
      outcome.interrupted = true;
      break;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    outcome.simulation_wall_time_s += wall;
    if (!opt.quiet)
      fmt::print("{:<14} {:>6}  {:>9} steps  {:8.3f} s wall  max|e| = {:.6g}{}\n", rc.name, r.ok ? "ok" : "FAILED",
                 r.steps, wall, r.metrics.max_abs_error, r.ok ? "" : "  (" + r.reason + ")");

    json metrics = json::object();
    for (const auto& m : metric_infos()) metrics[m.name] = number_or_null(r.metrics.*m.member);
    const auto& names = r.metrics.aux_names;
    auto aux = [&](const std::vector<double>& v) {
      json o = json::object();
      for (std::size_t k = 0; k < v.size() && k < names.size(); ++k) o[names[k]] = v[k];
      return o;
    };
    json ex = json::array();
    for (const auto& e : r.metrics.exceedances)
      ex.push_back({{"t_start_s", e.t_start_s}, {"t_end_s", e.t_end_s}, {"t_peak_s", e.t_peak_s},
                    {"peak_abs_error", e.peak_abs_error}, {"at_peak", aux(e.aux_at_peak)}});
    json profile = json::array();
    for (const auto& p : r.metrics.profile)
      profile.push_back({{"t_start_s", p.t_start_s}, {"t_end_s", p.t_end_s}, {"t_peak_s", p.t_peak_s},
                         {"max_abs_error", p.max_abs_error}, {"rms_error", p.rms_error}, {"at_peak", aux(p.aux_at_peak)}});
    json filters = json::array();
    for (const auto& f : rc.filters) filters.push_back(component_json(f));
    json run = {{"name", rc.name},
                {"status", r.ok ? "ok" : "failed"},
                {"reason", r.ok ? json(nullptr) : json(r.reason)},
                {"description", rc.description},
                {"paper", rc.paper},
                {"t_stop_s", r.t_stop_s},
                {"steps", r.steps},
                {"metrics", metrics},
                {"at_max_abs_error", aux(r.metrics.aux_at_max)},
                {"exceedances", ex},
                {"error_profile", profile},
                {"settings", params_json(rc.settings_config.effective)},
                {"reach_band_used", sim.reach_band()},
                {"components",
                 {{"plant", component_json(rc.plant)},
                  {"filters", filters},
                  {"actuator", component_json(rc.actuator)},
                  {"controller", component_json(rc.controller)},
                  {"controller_sample_period_s", rc.controller_period_s > 0 ? rc.controller_period_s : rc.settings.step_s},
                  {"saturation", params_json(rc.saturation_config.effective)},
                  {"sensor", params_json(rc.sensor_config.effective)}}},
                {"files", {{"signals", csv_name}, {"summary", rc.name + ".json"}}}};
    write_file_atomic(out / (rc.name + ".json"), run.dump(2) + "\n");
    runs.push_back(std::move(run));
    bool allowed = false;
    for (const auto& sc : st.sweeps)
      if (sc.name == rc.sweep) allowed = sc.allow_failures;
    outcome.runs.push_back({rc.name, std::move(r), wall, allowed, std::move(series)});
  }

  if (outcome.interrupted) return outcome;  // no summary, report or figures for an incomplete study
  std::vector<std::string> figure_files = write_figures(ps, out, opt.plots);
  for (const auto& f : write_convergence_figures(ps, outcome, out, opt.plots)) figure_files.push_back(f);
  write_file_atomic(out / st.report.file, make_report(ps, outcome, figure_files));
  json sweeps = json::array();
  for (const auto& sc : st.sweeps) {
    json cases = json::array();
    for (std::size_t c = 0; c < sc.runs.size(); ++c) {
      json values = json::object();
      for (std::size_t k = 0; k < sc.keys.size(); ++k) values[sc.keys[k]] = sc.values[c][k];
      cases.push_back({{"run", st.runs[sc.runs[c]].name}, {"values", values}});
    }
    const std::string best = best_case(ps, outcome, sc);
    sweeps.push_back({{"name", sc.name}, {"base", sc.base}, {"keys", sc.keys}, {"select", sc.select},
                      {"allow_failures", sc.allow_failures},
                      {"best", best.empty() ? json(nullptr) : json(best)}, {"cases", cases}});
  }

  json summary = {{"study", st.name},
                  {"description", st.description},
                  {"source", st.source.generic_string()},
                  {"vsclab_version", "0.1.0"},
                  {"metric_units", [] {
                     json u = json::object();
                     for (const auto& m : metric_infos()) u[m.name] = m.unit;
                     return u;
                   }()},
                  {"runs", runs},
                  {"sweeps", sweeps},
                  {"figures", figure_files},
                  {"report", st.report.file}};
  write_file_atomic(out / "summary.json", summary.dump(2) + "\n");
  return outcome;
}

}  // namespace vsclab
