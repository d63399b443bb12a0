#pragma once
/// \file fused_test2.h
/// Test 2 of the paper (studies/paper.toml, run "test2") written as one function over plain
/// arrays: the abstraction-cost baseline of the framework's loop. No virtual calls, spans,
/// std::vector state, metrics or recorder; the same arithmetic, in the same order, as
///   Pantograph (eqs. (1)–(4), unilateral contact, closed-form speed profile),
///   Integrator → FirstOrderLag (τ) → SecondOrderActuator (eq. 6) → Saturation,
///   Suboptimal2Vsc (eq. 16) sampled every step with its first-difference extremum detection,
///   odeint's runge_kutta4 with the command held over the step,
/// and the same sampling order as the simulator's step loop (step_loop.h): at t_k = t0 + k h,
/// output y(t_k), sensor (noise-free), controller sample, then the step [t_k, t_k + h]. So the
/// trajectory is the framework's to rounding (tests/bench/test_fused.cpp checks 1e-9 relative at
/// every step).
///
/// Stacked state (the framework's layout [plant | actuator | filters]):
///   x = [x_c, ẋ_c, x2, ẋ2, x3, ẋ3 | f, ḟ | integrator | lag]   (m, m/s | N, N/s | N | N)

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/core/actuators/second_order.h"
#include "vsclab/core/filters/first_order_lag.h"
#include "vsclab/core/filters/integrator.h"
#include "vsclab/core/metrics_accumulator.h"
#include "vsclab/core/simulator.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab::bench {

inline constexpr int kFusedStates = 10;
using FusedState = std::array<double, kFusedStates>;

/// Everything the fused loop needs. Take it from a framework simulator with fused_config(),
/// so no value is typed twice.
struct FusedTest2Config {
  PantographParams plant;  ///< contact must be "unilateral", initial_state "equilibrium"
  IntegratorParams integrator;
  FirstOrderLagParams lag;
  SecondOrderActuatorParams actuator;
  Suboptimal2VscParams controller;
  double lower_N = -std::numeric_limits<double>::infinity();  ///< saturation bounds [N]
  double upper_N = std::numeric_limits<double>::infinity();
  RunSettings run;  ///< the run's settings (the loop reads t0_s, t_end_s, step_s, reference)
  double reach_band = 0.0;  ///< the band of reaching_time_s (Simulator::reach_band())
  std::vector<PlantMetric> plant_metrics;  ///< the pantograph's own metrics (Plant::metrics())
};

/// The parameters of a framework simulator whose loop has Test 2's shape (pantograph,
/// second_order, [integrator, first_order_lag], vsc2 sampled every step, noise-free sensor
/// sampled every step, rk4, unilateral contact, equilibrium start); throws
/// std::invalid_argument naming what differs.
FusedTest2Config fused_config(const Simulator& sim);

/// The initial state: the pantograph's static equilibrium under the preload and
/// initial_wire_force_N at s0_m (K q = [0, f_c0, F], solved by the same LU as
/// Pantograph::equilibrium, so the start is bit-identical), the actuator at rest, the filters
/// at their initial outputs.
FusedState fused_initial_state(const FusedTest2Config& c);

struct FusedFinal {
  FusedState x{};          ///< the state at t_end
  std::int64_t steps = 0;  ///< integration steps taken
  double force_N = 0.0;    ///< λ(t_end)
};

/// Runs the loop and returns only the final state (no recording: the benchmark's case).
FusedFinal fused_test2_final(const FusedTest2Config& c);

struct FusedTrace {
  std::vector<double> t_s;      ///< t_k, k = 0 … steps
  std::vector<double> force_N;  ///< λ(t_k), the framework's column "y"
  std::vector<FusedState> x;    ///< the state at t_k (only if asked for)
};

/// Runs the loop and computes, at every step, the metrics the framework computes for the run
/// (the same MetricsAccumulator, fed the same samples): the fair baseline of the framework's
/// cost (bench/abstraction_cost.cpp's ratio_metrics/test2). The plant's aux signals are not
/// computed (they are reported at peaks only, not in the scalar metrics).
Metrics fused_test2_metrics(const FusedTest2Config& c);

/// Runs the loop and records λ (and the state if `with_states`) at every step.
FusedTrace fused_test2_trace(const FusedTest2Config& c, bool with_states = false);

}  // namespace vsclab::bench
