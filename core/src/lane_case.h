#pragma once
/// \file lane_case.h
/// (internal) One case of an ensemble, seen from the engine (ensemble_engine.h, compiled per
/// instruction set): its per-step work outside the continuous chain — references, sensor,
/// controller, metrics, divergence report — done by its own objects with the scalar run's code
/// (case_run.h), behind calls compiled for the baseline instruction set (lane_case.cpp). The
/// engine writes the chain's signals of the case's lane into the buffers below and reads the
/// command from cmd().

#include <atomic>
#include <cstdint>
#include <memory>

#include "vsclab/core/simulator.h"

namespace vsclab::detail {

class CaseRun;

class LaneCase {
 public:
  explicit LaneCase(const Simulator& sim);
  ~LaneCase();
  LaneCase(const LaneCase&) = delete;
  LaneCase& operator=(const LaneCase&) = delete;

  /// The case's signals (its Workspace): the engine writes the plant output y (before
  /// begin_step), the actuator output, the plant input and, with an input disturbance, reads
  /// the plant drive (after disturb_input); it reads the held command.
  double* y_true();
  double* act_out();
  double* plant_in();
  const double* plant_drive() const;
  const double* cmd() const;

  /// The stacked state's initial value (its Chain's layout; the controller's states are set at
  /// its first sample).
  void initial_state(double* x) const;
  /// Step k at t with y_true() set: references, output disturbance, sensor, controller sample.
  void begin_step(std::int64_t k, double t, double* x);
  /// begin_step() without the controller's sample: true when it is due at step k. Then either
  /// sample() samples the case's own law, or controller_inputs() prepares what a lane sample
  /// of the laws (LaneController) reads: sigma() and gains().
  bool measure(std::int64_t k, double t);
  void sample(std::int64_t k, double t, double* x);
  void controller_inputs(double t);
  const double* sigma() const;
  /// The scheduled parameters' values now (null when the case has no schedule).
  const double* gains() const;
  /// The law's memory and held command, which a lane sample reads and writes back.
  double* memory();
  double* command();
  /// After the step's first stage: σ, the plant's metric signals, the metrics of step k.
  void account(std::int64_t k, double t, const double* x);
  /// plant_drive = plant_in + d_in(t) (the loop has an input disturbance).
  void disturb_input(double t);
  /// The controller's continuous states' derivatives (x, dx: its slices of the stacked state).
  void controller_derivatives(double t, const double* x, double* dx) const;
  /// True when the cancel flag stops the run at step k (then the result says interrupted).
  bool interrupted(std::int64_t k, double t, const std::atomic<bool>* cancel);
  /// The end of the run whose step from t diverged (x: the state after it), as Simulator::run.
  void fail_diverged(const double* x, double t, std::int64_t k);
  bool ok() const;
  RunResult finish();

 private:
  std::unique_ptr<CaseRun> run_;
};

}  // namespace vsclab::detail
