#pragma once
/// \file lane_case.h
/// (internal) One case of an ensemble, seen from the engine (ensemble_engine.h, compiled per
/// instruction set): its per-step work outside the continuous chain — references, sensor,
/// controller, metrics, divergence report — done by its own objects with the scalar run's code
/// (case_run.h), behind calls compiled for the baseline instruction set (lane_case.cpp). The
/// engine writes the chain's signals of the case's lane into the buffers below and reads the
/// command from them (signals().cmd).

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "vsclab/core/simulator.h"

namespace vsclab::detail {

class CaseRun;

class LaneCase {
 public:
  /// `own_metrics`: the case accumulates its own metrics (account(), finish()); false when the
  /// lanes accumulate them (then metric_signals(), aux(), progress(), finish(Metrics)).
  LaneCase(const Simulator& sim, bool own_metrics);
  ~LaneCase();
  LaneCase(const LaneCase&) = delete;
  LaneCase& operator=(const LaneCase&) = delete;

  /// The case's signal buffers (its Workspace's, which keep their place for the run), taken
  /// once so that the engine reads and writes them without a call per lane and step. The
  /// engine writes the plant output y (before begin_step), the actuator output, the plant input
  /// and, with an input disturbance, reads the plant drive (after disturb_input) or writes it
  /// (the lanes' own d_in, for what the case's metrics read); it reads the
  /// held command, and for a lane sample of the laws σ (or the measurement and the reference)
  /// and the gains (after controller_inputs),
  /// reads the memory the law's first sample set and writes back the command.
  struct Signals {
    double* y_true;
    double* act_out;
    double* plant_in;
    double*
        plant_drive;  ///< plant_in + d_in(t): the engine writes it where the lanes evaluate d_in
    double* cmd;      ///< the held command
    const double* sigma;   ///< σ on the measurement (controller_inputs)
    const double* y_meas;  ///< the measurement (a law on it reads its first channels)
    const double* gains;   ///< the scheduled parameters' values now (null: no schedule)
    double* memory;        ///< the law's memory
    // What lane metrics read after metric_signals(): r_0, σ_0 on the true output, the plant's
    // metric signals.
    double* ref;  ///< the engine writes it where the lanes evaluate the references
    const double* sigma_true;
    const double* plant_signals;
  };
  const Signals& signals() const { return signals_; }

  /// The stacked state's initial value (its Chain's layout; the controller's states are set at
  /// its first sample).
  void initial_state(double* x) const;
  /// Step k at t with signals().y_true set: references, output disturbance, sensor, controller
  /// sample.
  void begin_step(std::int64_t k, double t, double* x);
  /// begin_step() without the controller's sample: true when it is due at step k. Then either
  /// sample() samples the case's own law, or controller_inputs() prepares what a lane sample
  /// of the laws (LaneController) reads: signals().sigma and signals().gains.
  bool measure(std::int64_t k, double t);
  void sample(std::int64_t k, double t, double* x);
  void controller_inputs(double t);
  /// The references at t (one per channel), as the scalar run's step at t fills them
  /// (fill_reference), for a measurement on the lanes with references that vary.
  const double* references(double t);
  /// The output disturbances at t (one per channel; the loop has them), as the scalar run's
  /// sensing at t adds them to y (Simulator::Impl::sense).
  const double* output_disturbances(double t);
  /// After the step's first stage: σ, the plant's metric signals, the metrics of step k (the
  /// case's own metrics). For metrics accumulated on the lanes, the pieces: metric_signals(),
  /// then aux() where a lane's metric wants them, progress(), and finish(Metrics) at the end.
  void account(std::int64_t k, double t, const double* x);
  void metric_signals(double t, const double* x);
  const std::vector<double>& aux(double t, const double* x);
  void progress(std::int64_t k, double t);
  /// plant_drive = plant_in + d_in(t) (the loop has an input disturbance).
  void disturb_input(double t);
  /// The controller's continuous states' derivatives (x, dx: its slices of the stacked state).
  void controller_derivatives(double t, const double* x, double* dx) const;
  /// True when the cancel flag stops the run at step k (then the result says interrupted); it is
  /// read every 1024 steps, so the engine calls this only then.
  bool interrupted(std::int64_t k, double t, const std::atomic<bool>* cancel);
  /// The end of the run whose step from t diverged (x: the state after it), as Simulator::run.
  void fail_diverged(const double* x, double t, std::int64_t k);
  bool ok() const;
  RunResult finish();
  RunResult finish(Metrics metrics);

 private:
  std::unique_ptr<CaseRun> run_;
  Signals signals_;
};

}  // namespace vsclab::detail
