#pragma once
/// \file simulator.h
/// The closed loop and its simulator (the loop's diagram: closed_loop.h).
///
/// All continuous states — plant, actuator, filters, controller — are stacked in one vector
/// [plant | actuator | filter 1 … n | controller] and integrated together by a fixed-step
/// Boost.Odeint stepper (euler, midpoint, rk4). At each step t_k = t0 + k h the simulator
///  1. evaluates the reference r(t_k) and the plant output y(t_k) (with the held command), adds
///     the output disturbance; 2. samples each sensor channel that is due; 3. samples the
///     controller if due: σ from the measurement and the reference, then the law, whose command
///     is held; 4. evaluates the step's first stage with that command, and for a plant with
///     direct feedthrough y(t_k) again with it; records and accumulates metrics (on the true
///     output); 5. integrates [t_k, t_k + h] with the held command and measurement, the input
///     disturbance evaluated at each stage. The simulator object is immutable: run() keeps all
///     state local, so one Simulator can run in several threads. Buffers are sized before the
///     loop; inside it the only allocations are odeint's one-time resize on the first step and a
///     new record when an exceedance interval or a profile window opens.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vsclab/core/closed_loop.h"
#include "vsclab/core/metrics.h"
#include "vsclab/core/run_settings.h"
#include "vsclab/core/signal_sink.h"

namespace vsclab {
namespace detail {
class CaseRun;
}

struct RunResult {
  bool ok = true;
  bool interrupted = false;  ///< stopped by the cancel flag (then ok = false too)
  std::string reason;        ///< why the run failed ("" if ok)
  double t_stop_s = 0.0;     ///< last time reached
  std::int64_t steps = 0;    ///< integration steps taken
  Metrics metrics;
};

class Simulator {
 public:
  /// Checks the loop (sizes along it, what the controller reads, the surface, the references,
  /// disturbances and sensor channels) and that the sample periods are integer multiples of the
  /// step; throws ConfigError otherwise.
  Simulator(ClosedLoop loop, RunSettings settings);
  ~Simulator();
  Simulator(Simulator&&) noexcept;

  const ClosedLoop& loop() const;
  const RunSettings& settings() const;
  int num_states() const;
  std::int64_t num_steps() const;
  /// The |e| band used for reaching_time_s (reach_band, or its default when reach_band = 0).
  double reach_band() const;
  /// Columns written to a SignalSink: t, reference, y_measured, y (one per plant output), command,
  /// filter<i>, actuator, plant_input (after the saturation), d_input and d_output (when the loop
  /// has them), sigma (with an explicit surface), then states ("plant.x2", "actuator.f", ...),
  /// the controller memory ("memory.e_M") and aux signals on request.
  std::vector<std::string> signal_names() const;
  /// The metrics a run reports: the generic ones (metric_infos()), then the plant's own
  /// (Plant::metrics()), each with its unit, doc and which way is better.
  std::vector<MetricDescription> metric_descriptions() const;

  /// Runs from t0_s to t_end_s. A non-finite or exploding state ends the run early with
  /// ok = false and a reason naming the time, the block and the state; metrics then cover what
  /// was simulated, and the sink's end() is called. If `cancel` becomes true (checked every 1024
  /// steps) the run stops with interrupted = true and the sink's abort() is called instead.
  /// The sink (optional) receives every decimation-th row.
  RunResult run(SignalSink* sink = nullptr, const std::atomic<bool>* cancel = nullptr) const;

 private:
  friend class detail::CaseRun;  // a run of a case, on the scalar or the ensemble path
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsclab
