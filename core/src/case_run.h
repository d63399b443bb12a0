#pragma once
/// \file case_run.h
/// (internal) One run of one case, without its continuous chain: the signals (Workspace), the
/// sensor's channel clocks, the controller's sample countdown, the metrics and the result. Each
/// step, the caller evaluates the chain (the plant output, then the first stage of the step) and
/// calls measure_and_sample() between the two and account() after them. Simulator::run does so
/// with the scalar stepper (simulator.cpp); the ensemble does so for each of its lanes
/// (lane_case.cpp), so a case computes the same operations on either path.
///
/// Inline: it runs at every step of the scalar path. Only units compiled for the baseline
/// instruction set include it (not the per-architecture lane units).

#include <fmt/format.h>

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "simulator_impl.h"
#include "vsclab/core/metrics_accumulator.h"

namespace vsclab::detail {

class CaseRun {
 public:
  /// The internals of `sim` (for the ensemble, which runs cases given as Simulators).
  static const Simulator::Impl& impl_of(const Simulator& sim) { return *sim.impl_; }

  /// `own_metrics`: the case accumulates its metrics (account(), finish()); an ensemble whose
  /// lanes accumulate them passes false, and the case then has no accumulator.
  explicit CaseRun(const Simulator::Impl& m, bool own_metrics = true)
      : m_(m),
        clocks_(m.grid.sensor),
        aux_values_(m.loop.plant->aux_names().size()),
        sources_(!m.loop.reference.empty()),
        d_out_(!m.loop.output_disturbance.empty()) {
    m.chain->init_workspace(
        w_, m.s.reference, m.recorder->columns().size(), m.recorder->num_aux(),
        static_cast<std::size_t>(m.loop.surface ? m.loop.surface->num_outputs() : 1),
        m.plant_signals);
    if (!m.schedules.empty()) w_.gains = m.gains0;
    if (own_metrics)
      acc_.emplace(m.s, m.reach_band, m.loop.plant->aux_names(), m.plant_metrics, m.plant_signals);
  }
  CaseRun(const CaseRun&) = delete;
  CaseRun& operator=(const CaseRun&) = delete;

  Workspace& workspace() { return w_; }
  const Simulator::Impl& simulator() const { return m_; }
  RunResult& result() { return res_; }

  /// Step k at time t, with w.y_true the plant output at (t, x): the references, the output
  /// disturbance, the sensor's due channels and, when due, the controller's sample (w.cmd).
  void measure_and_sample(std::int64_t k, double t, double* x) {
    if (measure(k, t)) m_.sample_controller(k, t, x, w_);
  }
  /// The output disturbance and the sensor's due channels of step k (the first part of
  /// measure_and_sample()); true when the controller samples at this step.
  bool measure(std::int64_t k, double t) {
    const bool sample_ctrl = to_ctrl_-- == 0;
    if (sample_ctrl) to_ctrl_ = m_.grid.ctrl_every - 1;
    if (d_out_) m_.sense(t, w_);
    const std::vector<double>& sensed = d_out_ ? w_.y_sensed : w_.y_true;
    for (std::size_t c = 0; c < clocks_.size(); ++c) {
      std::uint64_t j = 0;
      if (clocks_[c].tick(k, j)) w_.y_meas[c] = measurement(c, j, sensed[c]);
    }
    return sample_ctrl;
  }
  /// Sensor::measure(c, j, y), with the noise sample drawn once while it is held.
  double measurement(std::size_t c, std::uint64_t j, double y) {
    const Sensor& sensor = m_.loop.sensor;
    if (sensor.exact()) return sensor.measure(static_cast<int>(c), j, y);
    ChannelClock& clock = clocks_[c];
    if (j != clock.drawn_j) clock.drawn_j = j, clock.drawn = clock.draw(j);
    return sensor.with_noise(static_cast<int>(c), y, clock.drawn);
  }
  /// The references at t (w.ref), first in each step.
  void fill_reference(double t) {
    if (sources_) m_.fill_reference(t, w_);
  }

  /// After the step's first stage (w's chain signals at (t, x) with the new command): σ on the
  /// true output, the plant's metric signals and the metrics of step k.
  void account(std::int64_t k, double t, const double* x) {
    metric_signals(t, x);
    const StepSample sample{t,
                            w_.ref[0],
                            w_.y_true[0],
                            w_.sigma_true[0],
                            w_.cmd[0],
                            w_.plant_in[0],
                            m_.loop.saturation.active(w_.act_out[0]),
                            w_.plant_signals};
    if (acc_->add(sample)) acc_->store_aux(aux(t, x));
    progress(k, t);
  }
  /// What the metrics read at (t, x) besides the chain's signals: σ on the true output
  /// (w.sigma_true) and the plant's metric signals (w.plant_signals).
  void metric_signals(double t, const double* x) {
    m_.sliding_variable(w_.y_true, w_, w_.sigma_true);
    if (m_.plant_signals > 0)
      m_.loop.plant->metric_signals(t, plant_state(x), w_.y_true, w_.plant_signals);
  }
  /// The plant's aux signals at (t, x): what a metric records at a peak.
  const std::vector<double>& aux(double t, const double* x) {
    m_.loop.plant->aux(t, plant_state(x), ConstSpan(w_.pass.plant_u, w_.plant_in.size()),
                       aux_values_);
    return aux_values_;
  }
  /// The run has reached step k at t (RunResult::steps and t_stop_s).
  void progress(std::int64_t k, double t) {
    res_.t_stop_s = t;
    res_.steps = k;
  }

  /// The controller's continuous states' derivatives (x, dx: its slices of the stacked state)
  /// with the held command and measurement, as Chain::derivatives computes them.
  void controller_derivatives(double t, const double* x, double* dx) const {
    const Controller& c = *m_.loop.controller;
    const auto nc = static_cast<std::size_t>(c.num_states());
    c.derivatives(t, ConstSpan(x, nc), w_.y_meas, w_.ref, w_.cmd, Span(dx, nc));
  }

  /// Whether the cancel flag stops the run at step k (checked every 1024 steps); then the
  /// result says interrupted.
  bool interrupted(std::int64_t k, double t, const std::atomic<bool>* cancel) {
    if (!cancel || (k & 1023) != 0 || !cancel->load(std::memory_order_relaxed)) return false;
    res_.ok = false;
    res_.interrupted = true;
    res_.reason = fmt::format("interrupted at t = {} s", t);
    return true;
  }

  /// The result with the metrics of what was simulated: its own, or those accumulated for it
  /// elsewhere (the ensemble's lanes).
  RunResult finish() { return finish(acc_->finish()); }
  RunResult finish(Metrics metrics) {
    res_.metrics = std::move(metrics);
    return std::move(res_);
  }

 private:
  ConstSpan plant_state(const double* x) const {
    return ConstSpan(x, static_cast<std::size_t>(m_.loop.plant->num_states()));
  }

  const Simulator::Impl& m_;
  Workspace w_;
  std::vector<ChannelClock> clocks_;
  std::optional<MetricsAccumulator> acc_;  ///< its own metrics (not for an ensemble's lanes)
  std::vector<double> aux_values_;
  RunResult res_;
  std::int64_t to_ctrl_ = 0;  // countdown to the next controller sample
  bool sources_, d_out_;
};

}  // namespace vsclab::detail
