#pragma once
/// \file simulator.h
/// The closed loop and its simulator.
///
///   reference r ──► controller ──► filter 1 ─► … ─► filter n ─► actuator ─► saturation ─► plant ─►
///   y
///        (sampled, ZOH)   ▲                                                                    │
///                         └────────────────────────── sensor (sampled, noise, ZOH) ◄───────────┘
///
/// All continuous states — plant, actuator, filters, controller — are stacked in one vector
/// [plant | actuator | filter 1 … n | controller] and integrated together by a fixed-step
/// Boost.Odeint stepper (euler, midpoint, rk4). At each step t_k = t0 + k h the simulator
///  1. evaluates y(t_k); 2. samples the sensor if due; 3. samples the controller if due and holds
///  its command; 4. records and accumulates metrics; 5. integrates [t_k, t_k + h] with the held
///  command and measurement. The simulator object is immutable: run() keeps all state local,
///  so one Simulator can run in several threads. Buffers are sized before the loop; inside it
///  the only allocations are odeint's one-time resize on the first step and a new record when
///  an exceedance interval or a profile window opens.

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
  /// Checks that sizes agree along the loop and that the sample periods are integer multiples
  /// of the step; throws ConfigError otherwise.
  Simulator(ClosedLoop loop, RunSettings settings);
  ~Simulator();
  Simulator(Simulator&&) noexcept;

  const ClosedLoop& loop() const;
  const RunSettings& settings() const;
  int num_states() const;
  std::int64_t num_steps() const;
  /// The |e| band used for reaching_time_s (reach_band, or its default when reach_band = 0).
  double reach_band() const;
  /// Columns written to a SignalSink: t, reference, y_measured, y, command, filter<i>, actuator,
  /// plant_input, then states ("plant.x2", "actuator.f", ...) and aux signals on request.
  std::vector<std::string> signal_names() const;

  /// Runs from t0_s to t_end_s. A non-finite or exploding state ends the run early with
  /// ok = false and a reason naming the time, the block and the state; metrics then cover what
  /// was simulated, and the sink's end() is called. If `cancel` becomes true (checked every 1024
  /// steps) the run stops with interrupted = true and the sink's abort() is called instead.
  /// The sink (optional) receives every decimation-th row.
  RunResult run(SignalSink* sink = nullptr, const std::atomic<bool>* cancel = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsclab
