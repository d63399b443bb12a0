#pragma once
/// \file simulator_impl.h
/// (internal) What a Simulator holds: its loop, settings, time grid, chain and recorder, and
/// the per-step pieces of its run (references, sensing, σ, the controller's sample), shared by
/// Simulator::run (simulator.cpp) and the ensemble's per-case work (lane_case.cpp).

#include <atomic>
#include <memory>
#include <vector>

#include "chain.h"
#include "fixed_steppers.h"
#include "loop_checks.h"
#include "recorder.h"
#include "vsclab/core/simulator.h"

namespace vsclab {

struct Simulator::Impl {
  ClosedLoop loop;
  RunSettings s;
  detail::Schedule grid;
  double reach_band = 0.0;
  detail::StepperKind stepper = detail::StepperKind::Rk4;
  std::unique_ptr<detail::Chain> chain;  ///< views of `loop`'s blocks: built after loop is set
  std::unique_ptr<detail::Recorder> recorder;
  std::vector<PlantMetric> plant_metrics;
  std::size_t plant_signals = 0;
  int ny = 1;
  /// A schedule of loop.controller_schedules resolved: the entry of the law's
  /// schedulable_parameters() it sets, and its signal (gain_schedule.h, schedule_signal()).
  struct ScheduledGain {
    std::size_t schedule, gain;
    int signal;
  };
  std::vector<ScheduledGain> schedules;
  std::vector<double> gains0;  ///< the law's own values of its schedulable parameters

  /// Resolves loop.controller_schedules; throws ConfigError for a schedule the law or the
  /// loop cannot follow.
  void resolve_schedules();

  RunResult run(SignalSink* sink, const std::atomic<bool>* cancel) const;
  struct Steps;  ///< one run's steps for step_loop (simulator.cpp)
  /// r(t) of every measured channel, from the reference sources (closed_loop.h).
  void fill_reference(double t, detail::Workspace& w) const;
  /// The plant output with the output disturbance: what the sensor measures.
  void sense(double t, detail::Workspace& w) const;
  /// σ of the slot's surface (default σ = y_0 − r_0) of the output `y`.
  void sliding_variable(const std::vector<double>& y, detail::Workspace& w, Span sigma) const {
    if (loop.surface)
      loop.surface->evaluate(y, w.ref, sigma);
    else
      sigma[0] = y[0] - w.ref[0];
  }
  /// What the controller's sample at time t reads besides the measurement: σ (w.sigma) and
  /// the scheduled parameters' values (w.gains).
  void controller_inputs(double t, detail::Workspace& w) const;
  /// The controller's sample at step k of time t (controller_inputs() first).
  void sample_controller(std::int64_t k, double t, double* x, detail::Workspace& w) const;
  /// The end of a run whose step from t produced a NaN or a state beyond divergence_limit.
  void fail_diverged(const double* x, double t, std::int64_t k, RunResult& res) const;
  double default_reach_band() const;
};

}  // namespace vsclab
