// Ensemble stepping (ensemble.h): the cost per case-step of W cases of Test 2's chain stepped in
// lockstep, one SIMD lane per case, against the hand-fused single-case loop (fused_test2.h).
//   ensemble/test2/<arch>          W copies of paper.toml's test2      time_per_case_step
//   ensemble/robust/<arch>         the first W cases of robustness.toml's sweep on the vsc2 base
//                                  (one speed; each lane its own random catenary and noise seed)
//   ensemble/scheduled/<arch>      the first W cases of certified_design.toml's sweep of the
//                                  speed-scheduled 2-VSC (gain schedules on the lanes)
//   alone/scheduled                its first 8 cases one at a time: the scalar path's cost
//   ratio_ensemble/test2/<arch>    the fused loop and the ensemble alternating within every
//                                  iteration: ratio = ensemble per case-step / fused per step
//   allocs_ensemble/test2/<arch>   allocations per step of the ensemble's loop: (allocs(2N) −
//                                  allocs(N)) / N for whole runs of N and 2N steps, after one
//                                  unmeasured run of each
// <arch> is avx2 (W = 4) and avx512 (W = 8), each where the CPU has it.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "alloc_counter.h"
#include "cases.h"
#include "fused_test2.h"
#include "loops.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace vsclab::bench {
namespace {

std::unique_ptr<const Ensemble> ensemble_of(const std::vector<const Simulator*>& cases,
                                            LaneArch arch) {
  auto e = Ensemble::make(cases, arch);
  if (!e) throw std::runtime_error("ensemble_cost: the cases do not share an ensemble");
  return e;
}

std::vector<const Simulator*> copies(const Simulator& sim, LaneArch arch) {
  return std::vector<const Simulator*>(static_cast<std::size_t>(lane_width(arch)), &sim);
}

/// The first n cases of `ps`'s sweep `sweep` whose law is vsc2.
std::vector<const Simulator*> first_cases(const PreparedStudy& ps, const std::string& sweep,
                                          std::size_t n) {
  std::vector<const Simulator*> out;
  for (std::size_t i = 0; i < ps.study.runs.size() && out.size() < n; ++i)
    if (ps.study.runs[i].sweep == sweep && ps.study.runs[i].controller.type == "vsc2")
      out.push_back(&ps.simulators[i]);
  if (out.size() != n)
    throw std::runtime_error("ensemble_cost: too few vsc2 cases in sweep " + sweep);
  return out;
}

/// The first W cases of robustness.toml's sweep on the vsc2 base (loaded once).
std::vector<const Simulator*> robust_cases(LaneArch arch) {
  static const PreparedStudy ps = load_study(study_file("robustness.toml"), builtin_catalog());
  return first_cases(ps, "robust", static_cast<std::size_t>(lane_width(arch)));
}

/// The first n cases of certified_design.toml's sweep of the speed-scheduled 2-VSC (loaded once).
std::vector<const Simulator*> scheduled_cases(std::size_t n) {
  static const PreparedStudy ps =
      load_study(study_file("certified_design.toml"), builtin_catalog());
  return first_cases(ps, "wide_validation_scheduled", n);
}

/// The same cases one at a time (Simulator::run): the scalar path's cost per case-step.
void run_alone(benchmark::State& state, const std::vector<const Simulator*>& cases) {
  double case_steps = 0.0;
  for (auto _ : state)
    for (const Simulator* c : cases) {
      const RunResult r = c->run();
      benchmark::DoNotOptimize(r.metrics.max_abs_error);
      case_steps += static_cast<double>(r.steps);
    }
  state.counters["time_per_case_step"] =
      benchmark::Counter(case_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void run_ensemble(benchmark::State& state, const std::vector<const Simulator*>& cases,
                  LaneArch arch) {
  const auto e = ensemble_of(cases, arch);
  double case_steps = 0.0;
  for (auto _ : state) {
    const std::vector<RunResult> r = e->run();
    benchmark::DoNotOptimize(r.front().metrics.max_abs_error);
    for (const RunResult& x : r) case_steps += static_cast<double>(x.steps);
  }
  state.counters["time_per_case_step"] =
      benchmark::Counter(case_steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["lanes"] = lane_width(arch);
}

void lane_ratio(benchmark::State& state, LaneArch arch) {
  using Clock = std::chrono::steady_clock;
  const Simulator& sim = paper_simulator("test2");
  static const FusedTest2Config c = fused_config(sim);
  const auto e = ensemble_of(copies(sim, arch), arch);
  double t_fused = 0.0, t_ens = 0.0, steps = 0.0, case_steps = 0.0;
  for (auto _ : state) {
    const auto a = Clock::now();
    const FusedFinal f = fused_test2_final(c);
    benchmark::DoNotOptimize(f.force_N);
    const auto b = Clock::now();
    const std::vector<RunResult> r = e->run();
    benchmark::DoNotOptimize(r.front().metrics.max_abs_error);
    const auto d = Clock::now();
    t_fused += std::chrono::duration<double>(b - a).count();
    const double te = std::chrono::duration<double>(d - b).count();
    t_ens += te;
    steps += static_cast<double>(f.steps);
    for (const RunResult& x : r) case_steps += static_cast<double>(x.steps);
    state.SetIterationTime(te);
  }
  state.counters["fused_time_per_step"] = t_fused / steps;
  state.counters["ensemble_time_per_case_step"] = t_ens / case_steps;
  state.counters["ratio"] = (t_ens / case_steps) / (t_fused / steps);
}

void allocations(benchmark::State& state, LaneArch arch) {
  const RunConfig& run = paper_run("test2");
  const std::int64_t n = 2000;
  const Simulator half = make_simulator(run, [&](RunSettings& s) { set_steps(s, n); });
  const Simulator full = make_simulator(run, [&](RunSettings& s) { set_steps(s, 2 * n); });
  const auto eh = ensemble_of(copies(half, arch), arch);
  const auto ef = ensemble_of(copies(full, arch), arch);
  std::uint64_t a_n = 0, a_2n = 0;
  // One run of each first: the end-of-run spectrum keeps per-thread buffers (lane_spectrum.h)
  // and plans per length, which grow once to the longest window the thread has seen. Counted
  // in the measured runs, that growth is once per thread, not per step.
  benchmark::DoNotOptimize(ef->run());
  benchmark::DoNotOptimize(eh->run());
  for (auto _ : state) {
    a_n = allocations_during([&] { benchmark::DoNotOptimize(eh->run()); });
    a_2n = allocations_during([&] { benchmark::DoNotOptimize(ef->run()); });
  }
  state.counters["allocs_per_step"] =
      (static_cast<double>(a_2n) - static_cast<double>(a_n)) / static_cast<double>(n);
  state.counters["allocs_run_N"] = static_cast<double>(a_n);
  state.counters["allocs_run_2N"] = static_cast<double>(a_2n);
}

}  // namespace

void register_ensemble_cases() {
  std::vector<LaneArch> archs;
  const LaneArch best = best_lane_arch();
  if (best != LaneArch::Scalar) archs.push_back(LaneArch::Avx2);
  if (best == LaneArch::Avx512) archs.push_back(LaneArch::Avx512);
  for (const LaneArch arch : archs) {
    const std::string a = to_string(arch);
    benchmark::RegisterBenchmark(("ensemble/test2/" + a).c_str(), [arch](benchmark::State& s) {
      run_ensemble(s, copies(paper_simulator("test2"), arch), arch);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ensemble/robust/" + a).c_str(), [arch](benchmark::State& s) {
      run_ensemble(s, robust_cases(arch), arch);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ensemble/scheduled/" + a).c_str(), [arch](benchmark::State& s) {
      run_ensemble(s, scheduled_cases(static_cast<std::size_t>(lane_width(arch))), arch);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("ratio_ensemble/test2/" + a).c_str(),
                                 [arch](benchmark::State& s) { lane_ratio(s, arch); })
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("allocs_ensemble/test2/" + a).c_str(), [arch](
                                                                             benchmark::State& s) {
      allocations(s, arch);
    })->Iterations(1);
  }
  benchmark::RegisterBenchmark("alone/scheduled", [](benchmark::State& s) {
    run_alone(s, scheduled_cases(8));
  })->Unit(benchmark::kMillisecond);
}

}  // namespace vsclab::bench
