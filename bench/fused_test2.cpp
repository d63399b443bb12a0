// The hand-fused Test 2 loop. Every expression below is written in the same order as the block
// it replaces (plants/src/pantograph.cpp, core/include/vsclab/core/{filters,actuators}/*.h,
// controllers/src/suboptimal_2vsc.cpp) and as odeint's runge_kutta4, so the rounding is the
// same: explicit_generic_rk forms each stage as x + a_i1 h k1 + … with the coefficients
// multiplied by h first, sums left to right, and b = (1/6, 1/3, 1/3, 1/6) times h.

#include "fused_test2.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "vsclab/core/filters/first_order_lag.h"

namespace vsclab::bench {
namespace {

/// The loop's constants, copied to one local struct (what the blocks' constructors compute).
struct Consts {
  explicit Consts(const FusedTest2Config& c)
      : k1(c.plant.k1_N_per_m),
        b1(c.plant.b1_N_s_per_m),
        m2(c.plant.m2_kg),
        k2(c.plant.k2_N_per_m),
        b2(c.plant.b2_N_s_per_m),
        m3(c.plant.m3_kg),
        k3(c.plant.k3_N_per_m),
        b3(c.plant.b3_N_s_per_m),
        F(c.plant.preload_N),
        mc0(c.plant.mc0_kg),
        mc1(c.plant.mc1_kg),
        mc2(c.plant.mc2_kg),
        bc0(c.plant.bc0_N_s_per_m),
        bc1(c.plant.bc1_N_s_per_m),
        bc2(c.plant.bc2_N_s_per_m),
        kc0(c.plant.kc0_N_per_m),
        kc1(c.plant.kc1_N_per_m),
        kc2(c.plant.kc2_N_per_m),
        v_max(c.plant.v_max_m_s),
        t_ramp(c.plant.t_ramp_s),
        s0(c.plant.s0_m),
        accel(c.plant.t_ramp_s > 0.0 ? c.plant.v_max_m_s / c.plant.t_ramp_s : 0.0),
        wave(2.0 * std::numbers::pi / c.plant.span_m),
        k_int(c.integrator.gain),
        k_lag(c.lag.gain),
        inv_tau(1.0 / c.lag.tau_s),
        w(c.actuator.omega_n_rad_s),
        zeta(c.actuator.zeta),
        k_act(c.actuator.gain),
        lower(c.lower_N),
        upper(c.upper_N),
        V(c.controller.V),
        beta(c.controller.beta) {}
  double k1, b1, m2, k2, b2, m3, k3, b3, F;            // pantograph, eqs. (2)-(4)
  double mc0, mc1, mc2, bc0, bc1, bc2, kc0, kc1, kc2;  // catenary, eq. (1)
  double v_max, t_ramp, s0, accel, wave;               // speed profile and 2π/L
  double k_int, k_lag, inv_tau, w, zeta, k_act;        // integrator, pre-filter, actuator (6)
  double lower, upper, V, beta;                        // saturation, 2-VSC (16)
};

double sgn(double v) { return (v > 0.0) - (v < 0.0); }

double position_m(const Consts& c, double t) {
  if (t <= 0.0) return c.s0;
  if (t < c.t_ramp) return c.s0 + 0.5 * c.accel * t * t;
  return c.s0 + 0.5 * c.v_max * c.t_ramp + c.v_max * (t - c.t_ramp);
}

double contact_force(const Consts& c, const double* z) {
  const double raw = c.k1 * (z[2] - z[0]) + c.b1 * (z[3] - z[1]);
  return raw < 0.0 ? 0.0 : raw;  // eq. (4)
}

/// ẋ of the whole loop with the held command `v`.
void rhs(const Consts& c, double t, const double* x, double v, double* dx) {
  // Saturation of the actuator output (the wire can only pull).
  const double fc = std::clamp(x[6], c.lower, c.upper);
  // Integrator ẋ = K v; pre-filter ẋ = (K u − x)/τ with u the integrator output.
  dx[8] = c.k_int * v;
  dx[9] = (c.k_lag * x[8] - x[9]) * c.inv_tau;
  // Wire actuator (6), input the pre-filter output.
  dx[6] = x[7];
  dx[7] = c.w * c.w * (c.k_act * x[9] - x[6]) - 2.0 * c.zeta * c.w * x[7];
  // Catenary at the train position, eq. (1).
  const double s = position_m(c, t);
  const double c1 = std::cos(c.wave * s), c2 = 2.0 * c1 * c1 - 1.0;
  const double mc = c.mc0 + c.mc1 * c1 + c.mc2 * c2;
  const double bc = c.bc0 + c.bc1 * c1 + c.bc2 * c2;
  const double kc = c.kc0 + c.kc1 * c1 + c.kc2 * c2;
  // Pantograph, eqs. (2)–(4).
  double lambda = c.k1 * (x[2] - x[0]) + c.b1 * (x[3] - x[1]);
  if (lambda < 0.0) lambda = 0.0;
  const double rel_x = x[2] - x[4], rel_v = x[3] - x[5];
  dx[0] = x[1];
  dx[1] = (lambda - bc * x[1] - kc * x[0]) / mc;
  dx[2] = x[3];
  dx[3] = (-c.b2 * rel_v - c.k2 * rel_x + fc - lambda) / c.m2;
  dx[4] = x[5];
  dx[5] = (c.b2 * rel_v + c.k2 * rel_x - c.b3 * x[5] - c.k3 * x[4] + c.F) / c.m3;
}

/// The loop. Record: called with (t, λ, x, v) at every step when kRecord (after the sample).
template <bool kRecord, class Record>
FusedFinal run(const FusedTest2Config& cfg, Record&& record) {
  constexpr int n = kFusedStates;
  const Consts c(cfg);
  const double t0 = cfg.run.t0_s, h = cfg.run.step_s, r = cfg.run.reference;
  const auto steps = static_cast<std::int64_t>(std::llround((cfg.run.t_end_s - t0) / h));
  // odeint's coefficients: a_i · h and b_i · h, with 1/6 and 1/3 rounded first.
  const double a_half = 0.5 * h, b16 = (1.0 / 6.0) * h, b13 = (1.0 / 3.0) * h;
  double x[n], k1[n], k2[n], k3[n], k4[n], xt[n];
  const FusedState x0 = fused_initial_state(cfg);
  std::copy(x0.begin(), x0.end(), x);
  double e_prev = 0.0, e_m = 0.0, last_sign = 0.0, v = 0.0;  // the 2-VSC's memory and held command
  FusedFinal out;
  for (std::int64_t k = 0;; ++k) {
    const double t = t0 + static_cast<double>(k) * h;
    const double y =
        contact_force(c, x);  // output; the sensor is noise-free and samples every step
    // 2-VSC sample, eq. (16), with the first-difference extremum detection.
    const double e = y - r;
    if (k == 0) e_prev = e, e_m = e, last_sign = 0.0;
    const double d = sgn(e - e_prev);
    if (d != 0.0) {
      if (last_sign != 0.0 && d != last_sign) e_m = e_prev;
      last_sign = d;
    }
    e_prev = e;
    v = -c.V * sgn(e - c.beta * e_m);
    if constexpr (kRecord) record(t, y, x, v);
    if (k == steps) {
      out.steps = k;
      out.force_N = y;
      break;
    }
    // Classic RK4 with v held.
    rhs(c, t, x, v, k1);
    for (int i = 0; i < n; ++i) xt[i] = x[i] + a_half * k1[i];
    rhs(c, t + 0.5 * h, xt, v, k2);
    for (int i = 0; i < n; ++i) xt[i] = x[i] + a_half * k2[i];
    rhs(c, t + 0.5 * h, xt, v, k3);
    for (int i = 0; i < n; ++i) xt[i] = x[i] + h * k3[i];
    rhs(c, t + h, xt, v, k4);
    for (int i = 0; i < n; ++i) x[i] = x[i] + b16 * k1[i] + b13 * k2[i] + b13 * k3[i] + b16 * k4[i];
  }
  std::copy(x, x + n, out.x.begin());
  return out;
}

}  // namespace

FusedState fused_initial_state(const FusedTest2Config& cfg) {
  const PantographParams& p = cfg.plant;
  const Consts c(cfg);
  // Static balance of (2)-(4) in contact, K q = [0, f_c0, F] for q = [x_c, x2, x3], solved as
  // Pantograph::equilibrium does (setup, not the loop: the same LU keeps the start bit-identical).
  const double s = p.s0_m;
  const double c1 = std::cos(c.wave * s), c2 = 2.0 * c1 * c1 - 1.0;
  const double kc = p.kc0_N_per_m + p.kc1_N_per_m * c1 + p.kc2_N_per_m * c2;
  const double k1 = p.k1_N_per_m, k2 = p.k2_N_per_m, k3 = p.k3_N_per_m;
  Eigen::Matrix3d K;
  K << kc + k1, -k1, 0.0, -k1, k1 + k2, -k2, 0.0, -k2, k2 + k3;
  const Eigen::Vector3d q =
      K.partialPivLu().solve(Eigen::Vector3d(0.0, p.initial_wire_force_N, p.preload_N));
  FusedState x{};
  x[0] = q[0], x[2] = q[1], x[4] = q[2];  // velocities 0; actuator [f, f_dot] = 0
  x[8] = cfg.integrator.initial_output;
  x[9] = cfg.lag.initial_output;
  return x;
}

FusedFinal fused_test2_final(const FusedTest2Config& c) {
  return run<false>(c, [](double, double, const double*, double) {});
}

Metrics fused_test2_metrics(const FusedTest2Config& c) {
  MetricsAccumulator acc(c.run, c.reach_band, {}, c.plant_metrics, 2);
  const double r = c.run.reference;
  double signals[2];
  run<true>(c, [&](double t, double y, const double* x, double v) {
    // The framework's sample of this step: σ = e (the default surface), the command, the
    // saturated actuator output as the effort, the pantograph's signals [λ, contact lost].
    const double raw = c.plant.k1_N_per_m * (x[2] - x[0]) + c.plant.b1_N_s_per_m * (x[3] - x[1]);
    signals[0] = y;
    signals[1] = raw <= 0.0 ? 1.0 : 0.0;
    const bool saturated = x[6] < c.lower_N || x[6] > c.upper_N;
    acc.add({t, r, y, y - r, v, std::clamp(x[6], c.lower_N, c.upper_N), saturated,
             ConstSpan(signals, 2)});
  });
  return acc.finish();
}

FusedTrace fused_test2_trace(const FusedTest2Config& c, bool with_states) {
  FusedTrace tr;
  const auto n =
      static_cast<std::size_t>(std::llround((c.run.t_end_s - c.run.t0_s) / c.run.step_s)) + 1;
  tr.t_s.reserve(n);
  tr.force_N.reserve(n);
  if (with_states) tr.x.reserve(n);
  run<true>(c, [&](double t, double y, const double* x, double) {
    tr.t_s.push_back(t);
    tr.force_N.push_back(y);
    if (with_states) {
      FusedState s;
      std::copy(x, x + kFusedStates, s.begin());
      tr.x.push_back(s);
    }
  });
  return tr;
}

FusedTest2Config fused_config(const Simulator& sim) {
  const ClosedLoop& loop = sim.loop();
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("fused_config: the simulator is not Test 2's loop: " + what);
  };
  const auto* plant = dynamic_cast<const Pantograph*>(loop.plant.get());
  const auto* act = dynamic_cast<const SecondOrderActuator*>(loop.actuator.get());
  const auto* ctrl = dynamic_cast<const Suboptimal2Vsc*>(loop.controller.get());
  if (!plant) fail("the plant is not a pantograph");
  if (!act) fail("the actuator is not second_order");
  if (!ctrl) fail("the controller is not vsc2");
  if (loop.filters.size() != 2) fail("it needs exactly two filters");
  const auto* integ = dynamic_cast<const Integrator*>(loop.filters[0].get());
  const auto* lag = dynamic_cast<const FirstOrderLag*>(loop.filters[1].get());
  if (!integ || !lag) fail("the filters are not [integrator, first_order_lag]");
  const RunSettings& s = sim.settings();
  if (s.stepper != "rk4") fail("the stepper is " + s.stepper + ", not rk4");
  if (loop.controller_slot.sample_period_s != 0.0 &&
      loop.controller_slot.sample_period_s != s.step_s)
    fail("the controller is not sampled every step");
  const SensorParams& sp = loop.sensor.params();
  if (sp.noise != "none" || sp.quantization_step != std::vector<double>{0.0} ||
      (sp.sample_period_s != std::vector<double>{0.0} &&
       sp.sample_period_s != std::vector<double>{s.step_s}))
    fail("the sensor is not noise-free and sampled every step");
  if (plant->params().contact != "unilateral") fail("the contact is not unilateral");
  if (loop.surface || !loop.reference.empty() || !loop.input_disturbance.empty() ||
      !loop.output_disturbance.empty())
    fail("the loop has a surface, reference sources or disturbances");
  if (plant->params().initial_state != "equilibrium")
    fail("the plant does not start at its equilibrium");
  FusedTest2Config c;
  c.plant = plant->params();
  c.integrator = integ->params();
  c.lag = lag->params();
  c.actuator = act->params();
  c.controller = ctrl->params();
  c.lower_N = loop.saturation.lower();
  c.upper_N = loop.saturation.upper();
  c.run = s;
  c.reach_band = sim.reach_band();
  c.plant_metrics = plant->metrics();
  return c;
}

}  // namespace vsclab::bench
