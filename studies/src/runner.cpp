#include "vsclab/studies/runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <nlohmann/json.hpp>

#include "vsclab/core/csv_writer.h"
#include "vsclab/core/error.h"
#include "vsclab/core/version.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/case_record.h"
#include "vsclab/studies/figures.h"
#include "vsclab/studies/journal.h"
#include "vsclab/studies/progress.h"
#include "vsclab/studies/report.h"
#include "vsclab/studies/sweep_table.h"
#include "vsclab/studies/transport.h"

namespace vsclab {
namespace {

using json = nlohmann::ordered_json;

/// Passes rows on to `next` (the CSV file; none for a run without signals) and keeps (t, value)
/// of some signals in memory.
class CaptureSink final : public SignalSink {
 public:
  CaptureSink(SignalSink* next, const std::set<std::string>& signals,
              std::map<std::string, std::vector<std::pair<double, double>>>& into)
      : next_(next), signals_(signals), into_(into) {}
  void begin(const std::vector<std::string>& columns) override {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (signals_.count(columns[i])) cols_.emplace_back(i, &into_[columns[i]]);
    if (next_) next_->begin(columns);
  }
  void row(ConstSpan v) override {
    for (auto& [i, series] : cols_) series->emplace_back(v[0], v[i]);
    if (next_) next_->row(v);
  }
  void end() override {
    if (next_) next_->end();
  }
  void abort() override {
    if (next_) next_->abort();
  }

 private:
  SignalSink* next_;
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
  const MetricInfo* info = find_metric(sc.select);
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

namespace {

/// The configuration of a run as JSON: what its fingerprint covers and what summary.json shows.
json config_json(const RunConfig& rc, const Simulator& sim) {
  json filters = json::array();
  for (const auto& f : rc.filters) filters.push_back(component_json(f));
  return {{"settings", params_json(rc.settings_config.effective)},
          {"reach_band_used", sim.reach_band()},
          {"components",
           {{"plant", component_json(rc.plant)},
            {"filters", filters},
            {"actuator", component_json(rc.actuator)},
            {"controller", component_json(rc.controller)},
            {"controller_sample_period_s", rc.controller_slot.sample_period_s > 0 ? rc.controller_slot.sample_period_s : rc.settings.step_s},
            {"saturation", params_json(rc.saturation_config.effective)},
            {"sensor", params_json(rc.sensor_config.effective)}}}};
}

/// The entry of a run in summary.json (and its <run>.json).
json run_entry(const RunConfig& rc, const Simulator& sim, const RunResult& r) {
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
  json cfg = config_json(rc, sim);
  return {{"name", rc.name},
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
          {"settings", cfg["settings"]},
          {"reach_band_used", cfg["reach_band_used"]},
          {"components", cfg["components"]},
          {"files", {{"signals", rc.name + ".csv"}, {"summary", rc.name + ".json"}}}};
}

bool failure_allowed(const Study& st, const RunConfig& rc) {
  for (const auto& sc : st.sweeps)
    if (sc.name == rc.sweep) return sc.allow_failures;
  return false;
}

RunOutcome outcome_of(const Study& st, CaseRecord&& rec) {
  const RunConfig& rc = st.runs[rec.index];
  return {rc.name, std::move(rec.result), rec.wall_time_s, failure_allowed(st, rc), std::move(rec.series)};
}

}  // namespace

StudyOutcome run_study(const PreparedStudy& ps, const std::filesystem::path& out, const RunOptions& opt) {
  const auto t_start = std::chrono::steady_clock::now();
  const Study& st = ps.study;
  SingleProcess single;
  CaseTransport& tp = opt.transport ? *opt.transport : single;
  const bool writer = tp.rank() == 0;
  const std::size_t n = st.runs.size();
  const std::filesystem::path journal_dir = out / "journal";
  std::filesystem::create_directories(out);

  // Resume only what an interrupted run left: a journal and no summary.json. Every process
  // decides before any of them changes the folder.
  std::error_code ec;
  const bool can_resume = !opt.fresh && !std::filesystem::exists(out / "summary.json", ec) &&
                          std::filesystem::is_directory(journal_dir, ec);
  const bool fresh = tp.any(!can_resume);
  if (writer) {
    // An old summary or report must not pass for this run's while it is being produced.
    for (const std::string& stale : {std::string("summary.json"), st.report.file}) std::filesystem::remove(out / stale);
    if (fresh) std::filesystem::remove_all(journal_dir);
  }
  tp.barrier();

  std::map<std::string, std::set<std::string>> capture;  // run → signals compared with a reference
  for (const auto& c : st.report.convergence)
    if (!c.reference.empty()) {
      capture[c.reference].insert(c.signal);
      for (const auto& r : c.runs) capture[r].insert(c.signal);
    }
  static const std::set<std::string> kNone;
  auto captured = [&](const std::string& run) -> const std::set<std::string>& {
    const auto it = capture.find(run);
    return it == capture.end() ? kNone : it->second;
  };
  std::vector<std::string> fingerprints(n);
  for (std::size_t i = 0; i < n; ++i) {
    json key = config_json(st.runs[i], ps.simulators[i]);
    key["vsclab_version"] = kVersion;
    key["name"] = st.runs[i].name;
    key["description"] = st.runs[i].description;
    key["write_signals"] = st.runs[i].write_signals;
    key["captured"] = captured(st.runs[i].name);
    fingerprints[i] = fingerprint_of(key.dump());
  }

  std::vector<std::optional<CaseRecord>> records(n);
  StudyOutcome outcome;
  outcome.total_runs = n;
  outcome.writer = writer;
  if (!fresh) {
    for (auto& [i, rec] : Journal::read(journal_dir)) {
      if (i >= n || rec.run != st.runs[i].name || rec.fingerprint != fingerprints[i]) continue;
      if (st.runs[i].write_signals && (!std::filesystem::exists(out / (rec.run + ".csv"), ec) ||
                                       !std::filesystem::exists(out / (rec.run + ".json"), ec)))
        continue;
      records[i] = std::move(rec);
      ++outcome.resumed;
    }
  }
  tp.barrier();  // every process has read the journal before any appends to it

  // This process's share: every size-th run still to do.
  std::vector<std::size_t> mine;
  {
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (!records[i] && k++ % static_cast<std::size_t>(tp.size()) == static_cast<std::size_t>(tp.rank())) mine.push_back(i);
  }
  Journal journal(journal_dir, tp.rank());
  const std::string label = tp.size() > 1 ? fmt::format("{} [rank {}/{}]", st.name, tp.rank(), tp.size()) : st.name;
  Progress progress(opt.progress, label, mine.size() + (tp.size() > 1 ? 0 : outcome.resumed),
                    tp.size() > 1 ? 0 : outcome.resumed);
  std::atomic<std::size_t> next{0}, completed{0};
  std::atomic<bool> stop{false}, interrupted{false};
  std::mutex done_mutex;
  std::exception_ptr error;
  std::vector<std::string> my_lines(n);  // the record lines of this process's runs, by index
  double sim_wall = 0.0;

  auto work = [&] {
    while (!stop.load()) {
      if (opt.cancel && opt.cancel->load()) {
        interrupted = true;
        return;
      }
      const std::size_t k = next.fetch_add(1);
      if (k >= mine.size()) return;
      const std::size_t i = mine[k];
      try {
        const RunConfig& rc = st.runs[i];
        const Simulator& sim = ps.simulators[i];
        const std::set<std::string>& cap = captured(rc.name);
        std::optional<CsvWriter> csv;
        if (rc.write_signals) csv.emplace(out / (rc.name + ".csv"));
        SignalSink* file = csv ? &*csv : nullptr;
        CaseRecord rec;
        CaptureSink tee(file, cap, rec.series);
        SignalSink* sink = cap.empty() ? file : &tee;
        const auto t0 = std::chrono::steady_clock::now();
        RunResult r = sim.run(sink, opt.cancel);
        if (r.interrupted) {  // the CSV removed itself; nothing of this run is kept
          interrupted = true;
          return;
        }
        rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rec.index = i;
        rec.run = rc.name;
        rec.fingerprint = fingerprints[i];
        rec.result = std::move(r);
        // What is written comes from the record as read back, like a resumed or gathered run.
        std::string line = format_case_record(rec);
        std::optional<CaseRecord> back = parse_case_record(line);
        if (!back) throw std::logic_error("vsclab: a run record does not read back: " + rc.name);
        if (rc.write_signals) write_file_atomic(out / (rc.name + ".json"), run_entry(rc, sim, back->result).dump(2) + "\n");
        journal.append(line);
        std::lock_guard<std::mutex> lock(done_mutex);
        sim_wall += back->wall_time_s;
        const bool ok = back->result.ok;
        if (!opt.quiet && rc.write_signals) {
          std::lock_guard<std::mutex> plock(progress.mutex());
          progress.clear();
          fmt::print("{:<14} {:>6}  {:>9} steps  {:8.3f} s wall  max|e| = {:.6g}{}\n", rc.name, ok ? "ok" : "FAILED",
                     back->result.steps, back->wall_time_s, back->result.metrics.max_abs_error,
                     ok ? "" : "  (" + back->result.reason + ")");
          std::fflush(stdout);
        }
        my_lines[i] = std::move(line);
        records[i] = std::move(*back);
        progress.step(!ok);
        const std::size_t c = ++completed;
        if (opt.on_run_done) opt.on_run_done(c);
      } catch (...) {
        std::lock_guard<std::mutex> lock(done_mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads =
      std::max<std::size_t>(1, std::min<std::size_t>(opt.threads > 0 ? static_cast<std::size_t>(opt.threads) : hw,
                                                     std::max<std::size_t>(mine.size(), 1)));
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& th : pool) th.join();
  }
  if (error) std::rethrow_exception(error);
  if (!interrupted && completed == mine.size()) progress.finish();
  else progress.clear();
  outcome.computed = completed;
  outcome.simulation_wall_time_s = sim_wall;

  // Bring every process's records to rank 0.
  const bool any_interrupted = tp.any(interrupted.load());
  std::string mine_text;
  for (std::size_t i : mine)
    if (!my_lines[i].empty()) mine_text += my_lines[i];
  const std::vector<std::string> gathered = tp.gather(mine_text);
  auto finish_time = [&] {
    outcome.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  };
  if (!writer) {
    outcome.interrupted = any_interrupted;
    finish_time();
    return outcome;
  }
  for (std::size_t r = 1; r < gathered.size(); ++r) {
    std::size_t pos = 0;
    const std::string& text = gathered[r];
    while (pos < text.size()) {
      const std::size_t end = text.find('\n', pos);
      auto rec = parse_case_record(text.substr(pos, end - pos + 1));
      if (!rec || rec->index >= n) throw std::runtime_error(fmt::format("vsclab: a malformed run record from rank {}", r));
      const std::size_t i = rec->index;
      records[i] = std::move(*rec);
      pos = end + 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (records[i]) outcome.runs.push_back(outcome_of(st, std::move(*records[i])));
  if (any_interrupted || outcome.runs.size() != n) {
    outcome.interrupted = true;  // no summary, report or figures for an incomplete study
    finish_time();
    return outcome;
  }

  json runs = json::array();
  for (std::size_t i = 0; i < n; ++i)
    if (st.runs[i].write_signals) runs.push_back(run_entry(st.runs[i], ps.simulators[i], outcome.runs[i].result));
  std::vector<std::string> figure_files = write_figures(ps, out, opt.plots);
  for (const auto& f : write_convergence_figures(ps, outcome, out, opt.plots)) figure_files.push_back(f);
  for (const auto& f : write_sweep_figures(ps, outcome, out, opt.plots)) figure_files.push_back(f);
  json sweeps = json::array();
  for (const auto& sc : st.sweeps) {
    const std::vector<std::string> tables = write_sweep_tables(ps, outcome, sc, out);
    json cases = json::array();
    if (sc.signals)
      for (std::size_t c = 0; c < sc.runs.size(); ++c) {
        json values = json::object();
        for (std::size_t k = 0; k < sc.keys.size(); ++k) values[sc.keys[k]] = sc.values[c][k];
        cases.push_back({{"run", st.runs[sc.runs[c]].name}, {"values", values}});
      }
    const std::string best = best_case(ps, outcome, sc);
    sweeps.push_back({{"name", sc.name}, {"base", sc.base}, {"bases", sc.bases}, {"keys", sc.keys}, {"draws", sc.draws},
                      {"select", sc.select}, {"allow_failures", sc.allow_failures}, {"signals", sc.signals},
                      {"best", best.empty() ? json(nullptr) : json(best)}, {"tables", tables},
                      {"cases", cases}});
  }
  write_file_atomic(out / st.report.file, make_report(ps, outcome, figure_files));

  json summary = {{"study", st.name},
                  {"description", st.description},
                  {"source", st.source.generic_string()},
                  {"vsclab_version", kVersion},
                  {"seed", st.seed},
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
  finish_time();
  return outcome;
}

}  // namespace vsclab
