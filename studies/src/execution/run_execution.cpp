#include "execution/run_execution.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/thread_pool.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "execution/capture_sink.h"
#include "outputs/summary_json.h"
#include "vsclab/core/csv_writer.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/studies/journal.h"
#include "vsclab/studies/output_files.h"
#include "vsclab/studies/progress.h"

namespace vsclab {
namespace {

/// Threads for `runs` runs: `asked` (0: one per hardware thread), at most one per run.
std::size_t thread_count(int asked, std::size_t runs) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t want = asked > 0 ? static_cast<std::size_t>(asked) : hw;
  return std::max<std::size_t>(1, std::min(want, std::max<std::size_t>(runs, 1)));
}

/// The width of the run lines' name column: the longest name among the runs that print one.
std::size_t name_width(const Study& st, const std::vector<std::size_t>& mine) {
  std::size_t width = 0;
  for (std::size_t i : mine)
    if (st.runs[i].write_signals) width = std::max(width, st.runs[i].name.size());
  return width;
}

/// The progress line of one process: the runs it does, and those resumed if it is alone.
Progress make_progress(const RunOptions& opt, const Study& st, const CaseTransport& tp,
                       std::size_t todo, std::size_t resumed) {
  const bool alone = tp.size() == 1;
  const std::string label =
      alone ? st.name : fmt::format("{} [rank {}/{}]", st.name, tp.rank(), tp.size());
  return Progress(opt.progress, label, todo + (alone ? resumed : 0), alone ? resumed : 0);
}

/// The tasks of the pool: runs one by one, and the sweep cases that qualify for an ensemble (no
/// signals written or captured, chains that share one: ensemble.h) in groups of up to W cases of
/// the same sweep, each case joining the first open group it fits (a grid whose inner key is
/// the step interleaves cases that cannot share one), in the order of their first case.
std::vector<std::vector<std::size_t>> plan_tasks(const PreparedStudy& ps, const RunPlan& plan,
                                                 const std::vector<std::size_t>& mine,
                                                 const RunOptions& opt) {
  const LaneArch arch = best_lane_arch();
  const auto w = static_cast<std::size_t>(lane_width(arch));
  auto lane_case = [&](std::size_t i) {
    const RunConfig& rc = ps.study.runs[i];
    return opt.ensemble && w > 1 && !rc.sweep.empty() && !rc.write_signals &&
           plan.captured[i].empty();
  };
  std::vector<std::vector<std::size_t>> tasks;
  std::vector<std::size_t> open;  // the tasks that lane cases may still join
  for (std::size_t i : mine) {
    const bool lanes = lane_case(i);
    bool joined = false;
    for (std::size_t o = 0; lanes && !joined && o < open.size(); ++o) {
      std::vector<std::size_t>& g = tasks[open[o]];
      if (ps.study.runs[g.front()].sweep != ps.study.runs[i].sweep ||
          !Ensemble::compatible(ps.simulators[g.front()], ps.simulators[i]))
        continue;
      g.push_back(i);
      joined = true;
      if (g.size() == w) open.erase(open.begin() + static_cast<std::ptrdiff_t>(o));
    }
    if (joined) continue;
    tasks.push_back({i});
    if (lanes) open.push_back(tasks.size() - 1);
  }
  return tasks;
}

/// What the workers of one execution share. run_case() is what each task of the pool calls.
class Executor {
 public:
  Executor(const PreparedStudy& ps, const RunPlan& plan, const std::filesystem::path& out,
           const RunOptions& opt, const CaseTransport& tp, const std::vector<std::size_t>& mine,
           std::size_t resumed, std::vector<std::optional<CaseRecord>>& records)
      : ps_(ps),
        plan_(plan),
        out_(out),
        opt_(opt),
        records_(records),
        journal_(out / "journal", tp.rank()),
        progress_(make_progress(opt, ps.study, tp, mine.size(), resumed)),
        name_width_(name_width(ps.study, mine)),
        lines_(ps.study.runs.size()) {}

  /// Simulates run `i` and keeps its result, unless the study is stopping (an error on another
  /// thread, or cancel). The first exception is kept for finish().
  void run_case(std::size_t i) noexcept;
  /// Simulates the runs `group` (2 … W cases that share an ensemble) in lockstep and keeps
  /// their results, as run_case() would one by one (and case by case when a block of theirs has
  /// no lane path).
  void run_group(const std::vector<std::size_t>& group) noexcept;
  /// After every task ran: rethrows the first exception, or completes the progress line and
  /// returns what this process did.
  Execution finish(const std::vector<std::size_t>& mine);

 private:
  std::optional<CaseRecord> simulate(std::size_t i) const;
  /// The record of run i with its result.
  CaseRecord record(std::size_t i, RunResult&& r, double wall_time_s) const;
  /// Runs `work` unless the study is stopping; keeps the first exception for finish().
  template <class F>
  void guarded(F&& work) noexcept;
  void keep(std::size_t i, CaseRecord&& rec);
  void print_line(const std::string& name, const CaseRecord& rec);

  const PreparedStudy& ps_;
  const RunPlan& plan_;
  const std::filesystem::path& out_;
  const RunOptions& opt_;
  std::vector<std::optional<CaseRecord>>& records_;
  Journal journal_;
  Progress progress_;
  const std::size_t name_width_;
  std::atomic<bool> stop_{false}, interrupted_{false};
  std::mutex done_mutex_;  // guards what follows, and serialises on_run_done
  std::exception_ptr error_;
  std::vector<std::string> lines_;  // the record lines of the runs completed, by run index
  std::size_t completed_ = 0;
  std::atomic<std::size_t> in_lanes_{0};
  const LaneArch arch_ = best_lane_arch();
  double simulation_wall_time_s_ = 0.0;
};

void Executor::run_case(std::size_t i) noexcept {
  guarded([&] {
    std::optional<CaseRecord> rec = simulate(i);
    if (!rec) {  // interrupted: the CSV removed itself; nothing of this run is kept
      interrupted_ = true;
      return;
    }
    keep(i, std::move(*rec));
  });
}

void Executor::run_group(const std::vector<std::size_t>& group) noexcept {
  guarded([&] {
    std::vector<const Simulator*> cases;
    for (std::size_t i : group) cases.push_back(&ps_.simulators[i]);
    const auto t0 = std::chrono::steady_clock::now();
    const auto ensemble = Ensemble::make(cases, arch_);
    if (!ensemble) {  // a block without a lane path (a plug-in, the transfer function)
      for (std::size_t i : group) run_case(i);
      return;
    }
    std::vector<RunResult> results = ensemble->run(opt_.cancel);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (std::size_t j = 0; j < group.size(); ++j) {
      if (results[j].interrupted) {
        interrupted_ = true;
        return;
      }
      // The lanes share the wall time: each case's record holds its share.
      keep(group[j],
           record(group[j], std::move(results[j]), wall / static_cast<double>(group.size())));
      ++in_lanes_;
    }
  });
}

template <class F>
void Executor::guarded(F&& work) noexcept {
  if (stop_.load()) return;
  if (opt_.cancel && opt_.cancel->load()) {
    interrupted_ = true;
    return;
  }
  try {
    work();
  } catch (...) {
    std::lock_guard<std::mutex> lock(done_mutex_);
    if (!error_) error_ = std::current_exception();
    stop_ = true;
  }
}

CaseRecord Executor::record(std::size_t i, RunResult&& r, double wall_time_s) const {
  CaseRecord rec;
  rec.wall_time_s = wall_time_s;
  rec.index = i;
  rec.run = ps_.study.runs[i].name;
  rec.fingerprint = plan_.fingerprints[i];
  rec.result = std::move(r);
  return rec;
}

std::optional<CaseRecord> Executor::simulate(std::size_t i) const {
  const RunConfig& rc = ps_.study.runs[i];
  std::optional<CsvWriter> csv;
  if (rc.write_signals) csv.emplace(out_ / (rc.name + ".csv"));
  SignalSink* file = csv ? &*csv : nullptr;
  std::unique_ptr<SignalSink> wrapped;
  if (opt_.wrap_sink && rc.write_signals) wrapped = opt_.wrap_sink(i, file);
  if (wrapped) file = wrapped.get();
  decltype(CaseRecord::series) series;
  CaptureSink tee(file, plan_.captured[i], series);
  SignalSink* sink = plan_.captured[i].empty() ? file : &tee;
  const auto t0 = std::chrono::steady_clock::now();
  RunResult r = ps_.simulators[i].run(sink, opt_.cancel);
  if (r.interrupted) return std::nullopt;
  CaseRecord rec =
      record(i, std::move(r),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  rec.series = std::move(series);
  return rec;
}

void Executor::keep(std::size_t i, CaseRecord&& rec) {
  const RunConfig& rc = ps_.study.runs[i];
  // What is written comes from the record as read back, like a resumed or gathered run.
  std::string line = format_case_record(rec);
  std::optional<CaseRecord> back = parse_case_record(line);
  if (!back) throw std::logic_error("vsclab: a run record does not read back: " + rc.name);
  if (rc.write_signals)
    write_file_atomic(out_ / (rc.name + ".json"),
                      run_entry(rc, ps_.simulators[i], back->result).dump(2) + "\n");
  journal_.append(line);
  std::lock_guard<std::mutex> lock(done_mutex_);
  simulation_wall_time_s_ += back->wall_time_s;
  const bool ok = back->result.ok;
  if (!opt_.quiet && rc.write_signals) print_line(rc.name, *back);
  lines_[i] = std::move(line);
  records_[i] = std::move(*back);
  progress_.step(!ok);
  ++completed_;
  if (opt_.on_run_done) opt_.on_run_done(completed_);
}

void Executor::print_line(const std::string& name, const CaseRecord& rec) {
  const RunResult& r = rec.result;
  std::lock_guard<std::mutex> lock(progress_.mutex());
  progress_.clear();
  fmt::print("{:<{}} {:>6}  {:>9} steps  {:8.3f} s wall  max|e| = {:.6g}{}\n", name, name_width_,
             r.ok ? "ok" : "FAILED", r.steps, rec.wall_time_s, r.metrics.max_abs_error,
             r.ok ? "" : "  (" + r.reason + ")");
  std::fflush(stdout);
}

Execution Executor::finish(const std::vector<std::size_t>& mine) {
  if (error_) std::rethrow_exception(error_);
  Execution ex;
  ex.completed = completed_;
  ex.in_lanes = in_lanes_;
  ex.interrupted = interrupted_.load();
  ex.simulation_wall_time_s = simulation_wall_time_s_;
  if (!ex.interrupted && completed_ == mine.size())
    progress_.finish();
  else
    progress_.clear();
  for (std::size_t i : mine) ex.record_lines += lines_[i];
  return ex;
}

}  // namespace

Execution execute_runs(const PreparedStudy& ps, const RunPlan& plan,
                       const std::vector<std::size_t>& mine, const std::filesystem::path& out,
                       const RunOptions& opt, const CaseTransport& tp, std::size_t resumed,
                       std::vector<std::optional<CaseRecord>>& records) {
  Executor executor(ps, plan, out, opt, tp, mine, resumed, records);
  // Boost.Asio's pool (header-only in Boost >= 1.69, no Boost.System to link): one task per
  // run, taken in study order by whichever thread is free.
  const std::vector<std::vector<std::size_t>> tasks = plan_tasks(ps, plan, mine, opt);
  boost::asio::thread_pool pool(thread_count(opt.threads, tasks.size()));
  for (const auto& task : tasks)
    boost::asio::post(pool, [&executor, &task] {
      if (task.size() == 1)
        executor.run_case(task[0]);
      else
        executor.run_group(task);
    });
  pool.join();
  return executor.finish(mine);
}

}  // namespace vsclab
