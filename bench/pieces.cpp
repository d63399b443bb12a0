// The cost of the pieces of a loop, of the recorder, of a shrinking step, and of the whole
// paper study.
//   piece/plant_derivative/<plant>        one derivatives() call of every registered plant
//   (defaults) piece/controller_sample/<controller>  one sample() of every registered controller
//   (defaults) piece/spectrum/test2                  the chatter spectrum at the end of a test2 run
//   piece/spectrum_lanes/test2/<arch>     W such spectra one by one and on the batches at once
//                                         (core/src/lane_spectrum.h), alternating: ratio
//   piece/cos/<std|avx2|avx512>           cos of 4096 values spread as a tuning's lanes' ω s (0
//                                         to 60 rad): std::cos each, or the lanes' cos on the
//                                         batch (core/src/lane_cos.h); time_per_value
//   piece/sin/<std|avx2|avx512>           the same for sin (a sine source's lanes)
//   (per run) recorder/csv_row                      CsvWriter::row alone, test2's rows: time per
//   row, bytes/s recorder/test2/decimation:<n>         test2 streaming to a CSV file every n-th
//   step; row_overhead
//                                         = (run with sink − run without, measured alternately) /
//                                         rows
//   scaling/test2/h:<h>                   test2 at step h: time_per_sim_s (∝ 1/h expected),
//   time_per_step study/paper                           every run of studies/paper.toml in turn, no
//   sink

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "alloc_counter.h"
#include "cases.h"
#include "libm_sincos_table.h"
#include "loops.h"
#include "spectrum_parts.h"
#include "vsclab/core/csv_writer.h"
#include "vsclab/core/spectrum.h"
#include "vsclab/studies/builtin.h"

namespace vsclab::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

/// Allocations per call over the whole case (0 expected for an evaluation method).
void set_alloc_counter(benchmark::State& state, std::uint64_t allocs) {
  state.counters["allocs_per_call"] =
      static_cast<double>(allocs) /
      static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
}

void plant_derivative(benchmark::State& state, std::string name) {
  const auto plant = builtin_catalog().plants.create(name);
  std::vector<double> x(plant->num_states()), dx(plant->num_states()), u(plant->num_inputs(), 0.0);
  plant->initial_state(x);
  const double h = 1e-4;
  double t = 0.0;
  const std::uint64_t a = allocation_count();
  for (auto _ : state) {
    plant->derivatives(t, x, u, dx);
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
    t = t < 10.0 ? t + h : 0.0;  // sweeps the speed profile, as a run does
  }
  set_alloc_counter(state, allocation_count() - a);
}

/// cos of 4096 values of ω s in [0, 60) rad (the pantograph's catenary over 8 lanes at their own
/// speeds): std::cos each (arch Scalar) or the lanes' cos of `arch`.
void trig_values(benchmark::State& state, LaneArch arch, bool sine) {
  std::vector<double> x(4096), y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)  // a fixed spread: 0 … 60 rad, shuffled by 1021
    x[i] = 60.0 * static_cast<double>((i * 1021) % x.size()) / static_cast<double>(x.size());
  auto run = [&] {
    if (arch == LaneArch::Scalar) {
      for (std::size_t i = 0; i < x.size(); ++i) y[i] = sine ? std::sin(x[i]) : std::cos(x[i]);
      return true;
    }
#if VSCLAB_HAVE_LANES
    if (arch == LaneArch::Avx2)
      return sine ? detail::lane_sin_values<LaneArch::Avx2>(x.data(), y.data(), x.size())
                  : detail::lane_cos_values<LaneArch::Avx2>(x.data(), y.data(), x.size());
    return sine ? detail::lane_sin_values<LaneArch::Avx512>(x.data(), y.data(), x.size())
                : detail::lane_cos_values<LaneArch::Avx512>(x.data(), y.data(), x.size());
#else
    return false;
#endif
  };
  if (arch != LaneArch::Scalar && lane_width(best_lane_arch()) < lane_width(arch)) {
    state.SkipWithError("this CPU or build has no such lane path");
    return;
  }
  if (!run()) {
    state.SkipWithError("the lanes' cos or sin is not verified here: std's per lane");
    return;
  }
  for (auto _ : state) {
    run();
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  state.counters["time_per_value"] = benchmark::Counter(
      static_cast<double>(x.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void controller_sample(benchmark::State& state, std::string name) {
  const auto ctrl = builtin_catalog().controllers.create(name);
  // A measurement that rises and falls (extrema every few samples) around a reference of 100.
  std::vector<double> y(4096);
  for (std::size_t k = 0; k < y.size(); ++k)
    y[k] = 100.0 + 2.0 * std::sin(0.01 * static_cast<double>(k)) +
           0.1 * std::sin(1.3 * static_cast<double>(k));
  std::vector<double> memory(ctrl->memory_size()), x(ctrl->num_states()), u(ctrl->num_outputs());
  std::vector<double> meas(ctrl->num_inputs()), ref(ctrl->num_inputs(), 100.0);
  meas[0] = y[0];
  const double h = 1e-4;
  std::vector<double> sigma(ctrl->num_inputs());  // the default surface, sigma = y - r
  sigma[0] = meas[0] - ref[0];
  ctrl->reset(ControllerSample{0.0, h, meas, ref, sigma}, memory, x);
  std::size_t k = 0;
  const std::uint64_t a = allocation_count();
  for (auto _ : state) {
    meas[0] = y[k & 4095];
    sigma[0] = meas[0] - ref[0];
    ctrl->sample(ControllerSample{static_cast<double>(k) * h, h, meas, ref, sigma}, memory, x, u);
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
    ++k;
  }
  set_alloc_counter(state, allocation_count() - a);
}

/// Test2's error over its evaluation window, block-averaged as the simulator does (a 480 Hz
/// chatter on a slow wave, phase-shifted by `phase`), and the block's duration.
std::pair<std::vector<double>, double> test2_error(double phase = 0.0) {
  const RunSettings& s = paper_run("test2").settings;
  const double window_steps = (s.t_end_s - s.t_eval_start_s) / s.step_s + 1.0;
  const auto block =
      static_cast<std::int64_t>(std::ceil(window_steps / static_cast<double>(1 << 16)));
  std::vector<double> e(static_cast<std::size_t>(window_steps / static_cast<double>(block)));
  for (std::size_t k = 0; k < e.size(); ++k)
    e[k] = 0.3 * std::sin(2.0 * std::numbers::pi * 480.0 * s.step_s *
                              static_cast<double>(block * static_cast<std::int64_t>(k)) +
                          phase) +
           std::sin(0.7 * s.step_s * static_cast<double>(k));
  return {e, s.step_s * static_cast<double>(block)};
}

/// The chatter metric's spectrum at the end of a run (MetricsAccumulator::finish): test2's
/// error, then dominant_frequency_hz. A fixed cost per run, included in every run's
/// time_per_step.
void spectrum(benchmark::State& state) {
  const RunSettings& s = paper_run("test2").settings;
  const auto [e, dt] = test2_error();
  for (auto _ : state) benchmark::DoNotOptimize(dominant_frequency_hz(e, dt, s.chatter_min_hz));
  state.counters["samples"] = static_cast<double>(e.size());
  state.counters["per_step_of_test2"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * (s.t_end_s - s.t0_s) / s.step_s,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// The ensemble's spectra (core/src/lane_spectrum.h): W signals like test2's error (each its
/// own phase) through dominant_frequency_hz one by one, then on the batches of `arch` at once,
/// alternating in every iteration (manual time: the batches'). ratio = lanes / one by one.
void spectrum_lanes(benchmark::State& state, LaneArch arch) {
  using Clock = std::chrono::steady_clock;
  const std::size_t w = static_cast<std::size_t>(lane_width(arch));
  if (lane_width(best_lane_arch()) < lane_width(arch)) {
    state.SkipWithError("this CPU or build has no such lane path");
    return;
  }
  const double min_hz = paper_run("test2").settings.chatter_min_hz;
  std::vector<std::vector<double>> e;
  double dt = 0.0;
  for (std::size_t l = 0; l < w; ++l) {
    auto [signal, block_s] = test2_error(0.1 * static_cast<double>(l));
    e.push_back(std::move(signal));
    dt = block_s;
  }
  std::vector<double> x(e[0].size() * w), f(w);
  for (std::size_t i = 0; i < e[0].size(); ++i)
    for (std::size_t l = 0; l < w; ++l) x[i * w + l] = e[l][i];
  double t_one = 0.0, t_lanes = 0.0;
  for (auto _ : state) {
    const auto a = Clock::now();
    for (std::size_t l = 0; l < w; ++l) f[l] = dominant_frequency_hz(e[l], dt, min_hz);
    benchmark::DoNotOptimize(f.data());
    const auto b = Clock::now();
#if VSCLAB_HAVE_LANES
    if (arch == LaneArch::Avx2)
      detail::lane_dominant_frequencies_of<LaneArch::Avx2>(x.data(), e[0].size(), dt, min_hz,
                                                           f.data());
    else
      detail::lane_dominant_frequencies_of<LaneArch::Avx512>(x.data(), e[0].size(), dt, min_hz,
                                                             f.data());
#endif
    benchmark::DoNotOptimize(f.data());
    const auto c = Clock::now();
    t_one += std::chrono::duration<double>(b - a).count();
    t_lanes += std::chrono::duration<double>(c - b).count();
    state.SetIterationTime(std::chrono::duration<double>(c - b).count());
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(w);
  state.counters["one_by_one_per_signal"] = t_one / n;
  state.counters["lanes_per_signal"] = t_lanes / n;
  state.counters["ratio"] = t_lanes / t_one;
}

/// Keeps every row in memory.
class MemorySink final : public SignalSink {
 public:
  void begin(const std::vector<std::string>& columns) override { columns_ = columns; }
  void row(ConstSpan v) override { rows_.emplace_back(v.begin(), v.end()); }
  void end() override {}
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
};

std::filesystem::path temp_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / fmt::format("vsclab_bench_{}", ::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// CsvWriter::row on test2's own rows (its whole run at decimation 100, cycled).
void csv_row(benchmark::State& state) {
  static const MemorySink rows = [] {
    MemorySink s;
    make_simulator(paper_run("test2"), [](RunSettings& st) { st.decimation = 100; }).run(&s);
    return s;
  }();
  const auto path = temp_dir() / "csv_row.csv";
  std::uintmax_t bytes = 0;
  {
    CsvWriter w(path);
    w.begin(rows.columns());
    std::size_t k = 0;
    for (auto _ : state) {
      w.row(rows.rows()[k]);
      if (++k == rows.rows().size()) k = 0;
    }
    w.end();
    bytes = std::filesystem::file_size(path);
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.counters["columns"] = static_cast<double>(rows.columns().size());
}

void recorder_run(benchmark::State& state, std::int64_t decimation) {
  const Simulator sim =
      make_simulator(paper_run("test2"), [&](RunSettings& s) { s.decimation = decimation; });
  const auto path = temp_dir() / fmt::format("test2_d{}.csv", decimation);
  double with_sink = 0.0, without = 0.0;
  std::int64_t steps = 0, rows = 0;
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    auto a = Clock::now();
    benchmark::DoNotOptimize(sim.run(nullptr).steps);
    without += seconds_since(a);
    CsvWriter w(path);
    a = Clock::now();
    const RunResult r = sim.run(&w);
    const double t = seconds_since(a);
    with_sink += t;
    state.SetIterationTime(t);
    steps += r.steps;
    rows += static_cast<std::int64_t>(w.rows());
    bytes += std::filesystem::file_size(path);
  }
  std::filesystem::remove(path);
  set_step_counters(state, static_cast<double>(steps));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.counters["rows_per_run"] =
      static_cast<double>(rows) / static_cast<double>(state.iterations());
  state.counters["row_overhead"] = (with_sink - without) / static_cast<double>(rows);
  state.counters["sink_share"] = (with_sink - without) / with_sink;
}

void scaling(benchmark::State& state, double h) {
  const Simulator sim = make_simulator(paper_run("test2"), [&](RunSettings& s) { s.step_s = h; });
  const double simulated = sim.settings().t_end_s - sim.settings().t0_s;
  std::int64_t steps = 0;
  double sim_seconds = 0.0;
  for (auto _ : state) {
    const RunResult r = sim.run(nullptr);
    benchmark::DoNotOptimize(r.metrics.max_abs_error);
    steps += r.steps;
    sim_seconds += r.ok ? simulated : r.t_stop_s - sim.settings().t0_s;
  }
  set_step_counters(state, static_cast<double>(steps));
  state.counters["time_per_sim_s"] =
      benchmark::Counter(sim_seconds, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["h"] = h;
  state.counters["run_s"] = simulated;
}

void paper_study_run(benchmark::State& state) {
  const PreparedStudy& ps = paper_study();
  std::int64_t steps = 0;
  for (auto _ : state)
    for (const Simulator& sim : ps.simulators) {
      const RunResult r = sim.run(nullptr);
      benchmark::DoNotOptimize(r.metrics.max_abs_error);
      steps += r.steps;
    }
  set_step_counters(state, static_cast<double>(steps));
  state.counters["runs"] = static_cast<double>(ps.simulators.size());
}

}  // namespace

void register_piece_cases() {
  for (const std::string& name : builtin_catalog().plants.names())
    benchmark::RegisterBenchmark(("piece/plant_derivative/" + name).c_str(), plant_derivative,
                                 name);
  for (const std::string& name : builtin_catalog().controllers.names())
    benchmark::RegisterBenchmark(("piece/controller_sample/" + name).c_str(), controller_sample,
                                 name);
  benchmark::RegisterBenchmark("piece/spectrum/test2", spectrum)->Unit(benchmark::kMillisecond);
  for (const LaneArch a : {LaneArch::Avx2, LaneArch::Avx512})
    benchmark::RegisterBenchmark(
        (std::string("piece/spectrum_lanes/test2/") + to_string(a)).c_str(), spectrum_lanes, a)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  for (const bool sine : {false, true})
    for (const LaneArch a : {LaneArch::Scalar, LaneArch::Avx2, LaneArch::Avx512})
      benchmark::RegisterBenchmark(fmt::format("piece/{}/{}", sine ? "sin" : "cos",
                                               a == LaneArch::Scalar ? "std" : to_string(a))
                                       .c_str(),
                                   trig_values, a, sine);
  benchmark::RegisterBenchmark("recorder/csv_row", csv_row);
  for (std::int64_t d : {1, 100})
    benchmark::RegisterBenchmark(fmt::format("recorder/test2/decimation:{}", d).c_str(),
                                 recorder_run, d)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
  for (double h : {4e-4, 2e-4, 1e-4, 5e-5, 2.5e-5})
    benchmark::RegisterBenchmark(fmt::format("scaling/test2/h:{:g}", h).c_str(), scaling, h)
        ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("study/paper", paper_study_run)->Unit(benchmark::kMillisecond);
}

void remove_temp_files() {
  std::error_code ec;
  std::filesystem::remove_all(temp_dir(), ec);
}

}  // namespace vsclab::bench
