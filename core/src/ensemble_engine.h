#pragma once
/// \file ensemble_engine.h
/// (internal) The ensemble engine: W cases stepped in lockstep, their stacked states and chain
/// signals as lane arrays (lanes.h: value i of lane l at [i * W + l]). Included only by the
/// per-architecture units (lanes_instances.inc), after lane_batch.h.
///
/// The step loop is Simulator::run's (step_loop.h), with the W lanes' steps (Steps below): the
/// plant output; the sensor, σ, scheduled parameters and sample, on the lanes or per lane
/// (LaneCase, baseline code; ensemble_measure.h, included at the end); the first stage; the
/// metrics, on the lanes or per lane; then the stepper's other stages. The chain's pass is the
/// scalar chain's (chain_pass.h) on batches of the lane blocks; the steppers are the scalar path's
/// (odeint_steppers.h: odeint's euler, midpoint and runge_kutta4) over the lane arrays with
/// LaneAlgebra (lane_algebra.h), and the divergence check is the scalar path's (divergence.h) on
/// batches, so each lane's trajectory is its scalar run's to the bit. A lane whose step diverges is
/// reported by its case and no longer sampled or accounted (its arithmetic goes on, unread). At the
/// end, the lanes' spectra are transformed on the batches (lane_spectrum.h).

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "chain_pass.h"
#include "divergence.h"
#include "ensemble_setup.h"
#include "lane_algebra.h"
#include "lane_allocator.h"
#include "lane_spectrum.h"
#include "metrics_accumulator_impl.h"
#include "odeint_steppers.h"
#include "step_loop.h"
#include "vsclab/core/lane_batch.h"

namespace vsclab::detail {

template <class Batch>
class LaneEnsemble final : public Ensemble {
 public:
  static constexpr std::size_t W = Batch::size;

  LaneEnsemble(EnsembleSetup setup, LaneArch arch) : s_(std::move(setup)), arch_(arch) {
    std::size_t off = 0;
    for (const int n : s_.filter_outputs) {
      fout_off_.push_back(off);
      off += static_cast<std::size_t>(n);
    }
    n_fout_ = off;
  }

  std::vector<RunResult> run(const std::atomic<bool>* cancel) const override;
  LaneArch arch() const override { return arch_; }
  std::size_t size() const override { return s_.real; }
  bool samples_on_lanes() const override { return s_.lane_measure; }
  bool sources_on_lanes() const override {
    return (!s_.input_disturbance || !s_.d_in.empty()) && (!s_.varying_refs || !s_.refs.empty()) &&
           (!s_.output_disturbed || !s_.d_out.empty());
  }

 private:
  /// A lane array, its start aligned to a cache line: with W · 8 bytes per value, every batch
  /// of it is then aligned too (no load or store across two lines, whatever the heap gives).
  using LaneArray = std::vector<double, LaneAllocator<double, Batch>>;
  /// A stacked state of W lanes (value i of lane l at [i * W + l]), as odeint steps it.
  using LaneState = LaneArray;
  using Algebra = LaneAlgebra<Batch>;

  /// One run's lane arrays, cases and steppers (each odeint stepper sizes its stages when used).
  struct Run {
    std::vector<std::unique_ptr<LaneCase>> cases;
    std::array<bool, W> active{};
    LaneState x, k1;  ///< the state and its derivative at the step's start (the first stage)
    steppers::Euler<LaneState, Algebra> euler;
    steppers::Midpoint<LaneState, Algebra> midpoint;
    steppers::Rk4<LaneState, Algebra> rk4;
    LaneArray cmd, fout, act, pin, pdrive, y;
    ChainPass<Batch, LaneBlock> pass;  ///< the chain's lane blocks on these buffers
    LaneArray sigma, memory, gains;    ///< the lane sample's σ, memory and gains
    LaneArray meas, refs;  ///< a lane sample on the measurement: the measurement, the reference
    /// The measurement on the lanes (s_.lane_measure): each lane's noise on each measured
    /// channel, sample j, and its output disturbances d(t) (s_.output_disturbed).
    LaneArray noise, dout;
    std::int64_t noise_j = -1;  ///< -1: none drawn
    // The metrics on the lanes (s_.lane_metrics): r_0, σ_0 and the plant's metric signals of
    // each lane, the accumulator, and each lane's metrics once its run has ended.
    LaneArray mref, sigma0, psig;  ///< mref: r of each measured channel (channel 0 first)
    std::vector<Batch> psig_b;
    std::optional<BasicMetricsAccumulator<Batch>> acc;
    std::array<Metrics, W> metrics;
    std::vector<double> xs;       ///< lane l's stacked state at [l * n, (l + 1) * n): what it reads
    std::vector<double> xc, dxc;  ///< one lane's controller states and their derivatives
    double* lane_state(std::size_t l, std::size_t n) { return xs.data() + l * n; }
  };

  static std::size_t z(int n) { return static_cast<std::size_t>(n); }
  static Batch lanes_of(const std::vector<double>& v) { return Batch::load_unaligned(v.data()); }

  void derivatives(double t, const double* x, double* dx, Run& r) const;
  void step(double t, double h, Run& r) const;
  void gather_state(Run& r, std::size_t l) const {
    const std::size_t n = z(s_.n_states);
    double* xl = r.lane_state(l, n);
    for (std::size_t i = 0; i < n; ++i) xl[i] = r.x[i * W + l];
  }
  /// Lane l's plant output and stacked state into its case (what its per-lane work reads).
  void to_case(Run& r, std::size_t l) const {
    const LaneCase::Signals& sig = r.cases[l]->signals();
    for (std::size_t i = 0; i < z(s_.n_y); ++i) sig.y_true[i] = r.y[i * W + l];
    gather_state(r, l);
  }
  /// Lane l's plant input into its case, and its plant drive where the lanes evaluate the
  /// input disturbance (what the case's metrics and aux signals read).
  void to_case_input(Run& r, std::size_t l) const {
    const LaneCase::Signals& sig = r.cases[l]->signals();
    for (std::size_t i = 0; i < z(s_.n_plant_in); ++i) sig.plant_in[i] = r.pin[i * W + l];
    if (!s_.d_in.empty())
      for (std::size_t i = 0; i < z(s_.n_plant_in); ++i) sig.plant_drive[i] = r.pdrive[i * W + l];
  }
  void check_divergence(double t, std::int64_t k, Run& r) const;
  /// The references, sensor and controller sample of step k in every active lane: each lane's
  /// own law, or one lane sample of them all (s_.controller) after the first step.
  void begin_step(std::int64_t k, double t, Run& r) const;
  /// begin_step() after the first step with s_.lane_measure: on the lanes, the channels measured,
  /// σ, the scheduled parameters and the sample (each lane's noise drawn when due).
  void measure_lanes(std::int64_t k, double t, Run& r) const;
  /// measure_lanes() on NM channels (0: s_.n_meas, read at run time).
  template <std::size_t NM>
  void measure_lanes_n(std::int64_t k, double t, Run& r) const;
  void lane_sample(std::int64_t k, Run& r) const;
  /// The lanes' held measurement and reference, which the laws' states' derivatives read.
  LaneSampleInputs held_inputs(const Run& r) const {
    return {.measured = r.meas.data(),
            .reference = s_.lane_measure ? r.mref.data() : r.refs.data()};
  }
  /// The chain's pass of run r (its links into r's buffers).
  void make_pass(Run& r) const;
  /// The metrics of the step at t on the lanes (s_.lane_metrics): each lane's σ and plant signals,
  /// then one add() for all, then the aux values where a lane's metric wants them.
  void account_lanes(double t, Run& r) const;
  /// The end of lane l's run: no more steps, and its metrics when they are on the lanes. Its
  /// case has its last step (LaneCase::progress) and its reason.
  void end_lane(std::size_t l, Run& r) const;
  struct Steps;

  EnsembleSetup s_;
  LaneArch arch_;
  std::vector<std::size_t> fout_off_;
  std::size_t n_fout_ = 0;
};

template <class Batch>
void LaneEnsemble<Batch>::derivatives(double t, const double* x, double* dx, Run& r) const {
  // The input disturbance: on the lanes (s_.d_in), or each active lane's plant input through
  // its case's sources.
  const auto disturb = [this, &r](double ts) {
    if (!s_.d_in.empty()) {
      for (std::size_t i = 0; i < z(s_.n_plant_in); ++i) {
        double* drive = r.pdrive.data() + i * W;
        s_.d_in[i]->evaluate(ts, drive, nullptr, nullptr);  // d_in(t), then plant_in + d_in(t)
        (Batch::load_aligned(r.pin.data() + i * W) + Batch::load_aligned(drive))
            .store_aligned(drive);
      }
      return;
    }
    for (std::size_t l = 0; l < W; ++l) {
      if (!r.active[l]) continue;
      LaneCase& c = *r.cases[l];
      const LaneCase::Signals& sig = c.signals();
      for (std::size_t i = 0; i < z(s_.n_plant_in); ++i) sig.plant_in[i] = r.pin[i * W + l];
      c.disturb_input(ts);
      for (std::size_t i = 0; i < z(s_.n_plant_in); ++i) r.pdrive[i * W + l] = sig.plant_drive[i];
    }
  };
  // The controller's states: the laws' lane derivatives with the lanes' held measurement and
  // reference, or each lane's law with its case's held command and measurement.
  const auto controller = [this, &r](double ts, const double* xs, double* dxs) {
    const std::size_t nc = z(s_.n_controller), off_c = z(s_.off_controller);
    if (s_.controller) {
      s_.controller->derivatives(held_inputs(r), xs + off_c * W, dxs + off_c * W);
      return;
    }
    for (std::size_t l = 0; l < W; ++l) {
      for (std::size_t i = 0; i < nc; ++i) r.xc[i] = xs[(off_c + i) * W + l];
      if (r.active[l]) r.cases[l]->controller_derivatives(ts, r.xc.data(), r.dxc.data());
      for (std::size_t i = 0; i < nc; ++i) dxs[(off_c + i) * W + l] = r.active[l] ? r.dxc[i] : 0.0;
    }
  };
  r.pass.derivatives(t, x, dx, disturb, controller);
}

template <class Batch>
void LaneEnsemble<Batch>::step(double t, double h, Run& r) const {
  // odeint's do_step(sys, x, dxdt, t, h): k1 = r.k1, from the step's first stage.
  auto rhs = [this, &r](const LaneState& x, LaneState& dx, double ts) {
    derivatives(ts, x.data(), dx.data(), r);
  };
  switch (s_.stepper) {
    case StepperKind::Euler:
      r.euler.do_step(rhs, r.x, r.k1, t, h);
      return;
    case StepperKind::Midpoint:
      r.midpoint.do_step(rhs, r.x, r.k1, t, h);
      return;
    case StepperKind::Rk4:
      r.rk4.do_step(rhs, r.x, r.k1, t, h);
      return;
  }
}

template <class Batch>
void LaneEnsemble<Batch>::check_divergence(double t, std::int64_t k, Run& r) const {
  // As the scalar stepper: the sum of magnitudes within the limit clears a lane (usually all at
  // once); otherwise the states are compared one by one, and the case reports the first bad one.
  const std::size_t n = z(s_.n_states);
  const auto load = [&r](std::size_t i) { return Batch::load_unaligned(&r.x[i * W]); };
  const auto clear = magnitude_sum<Batch>(n, load) <= lanes_of(s_.limit);
  if (xsimd::all(clear)) return;
  alignas(64) std::array<double, W> within{};
  xsimd::select(clear, Batch(1.0), Batch(0.0)).store_unaligned(within.data());
  for (std::size_t l = 0; l < W; ++l) {
    if (!r.active[l] || within[l] != 0.0) continue;
    if (!any_beyond(r.x.data() + l, n, W, s_.limit[l])) continue;
    gather_state(r, l);
    r.cases[l]->progress(k, t);  // the last step accounted, as the scalar run's
    r.cases[l]->fail_diverged(r.lane_state(l, n), t, k);
    if (!r.cases[l]->ok()) end_lane(l, r);
  }
}

template <class Batch>
void LaneEnsemble<Batch>::make_pass(Run& r) const {
  ChainPass<Batch, LaneBlock>& p = r.pass;
  const double* in = r.cmd.data();
  for (std::size_t i = 0; i < s_.filters.size(); ++i) {
    double* out = r.fout.data() + fout_off_[i] * W;
    p.filters.push_back({s_.filters[i].get(), z(s_.off_filters[i]) * W, in, out});
    in = out;
  }
  p.actuator = {s_.actuator.get(), z(s_.off_actuator) * W, in, r.act.data()};
  p.plant = s_.plant.get();
  p.plant_in = r.pin.data();
  p.plant_u = s_.input_disturbance ? r.pdrive.data() : r.pin.data();
  p.nu = z(s_.n_plant_in);
  p.lower = lanes_of(s_.sat_lower);
  p.upper = lanes_of(s_.sat_upper);
  p.disturbed = s_.input_disturbance;
  p.controller_states = s_.n_controller > 0;
}

template <class Batch>
void LaneEnsemble<Batch>::account_lanes(double t, Run& r) const {
  const std::size_t n = z(s_.n_states), np = z(s_.n_plant_signals);
  // σ on the true output and the plant's metric signals: on the lanes with the measurement
  // (the default σ = y_0 − r_0) when the plant's type has its signals on lanes; otherwise each
  // lane's case computes them.
  if (s_.lane_measure &&
      (np == 0 || s_.plant->metric_signals(t, r.x.data(), r.y.data(), np, r.psig.data()))) {
    if (s_.surface)  // the surface on the true output and the references (sliding_variable)
      s_.surface->evaluate(r.y.data(), r.mref.data(), r.sigma0.data());
    else
      (Batch::load_aligned(r.y.data()) - Batch::load_aligned(r.mref.data()))
          .store_aligned(r.sigma0.data());
  } else {
    for (std::size_t l = 0; l < W; ++l) {
      if (!r.active[l]) continue;
      LaneCase& c = *r.cases[l];
      const LaneCase::Signals& sig = c.signals();
      if (s_.lane_measure) to_case(r, l);  // not done at the step's start
      if (!s_.refs.empty())  // r(t) from the lanes (LaneCase::references is not called)
        for (std::size_t i = 0; i < z(s_.n_meas); ++i) sig.ref[i] = r.mref[i * W + l];
      c.metric_signals(t, r.lane_state(l, n));
      r.mref[l] = sig.ref[0];
      r.sigma0[l] = sig.sigma_true[0];
      for (std::size_t i = 0; i < np; ++i) r.psig[i * W + l] = sig.plant_signals[i];
    }
  }
  for (std::size_t i = 0; i < np; ++i) r.psig_b[i] = Batch::load_aligned(r.psig.data() + i * W);
  // Channel 0 of the command, the actuator output and the plant input; Saturation::active.
  const Batch act = Batch::load_aligned(r.act.data());
  const BasicStepSample<Batch> sample{t,
                                      Batch::load_aligned(r.mref.data()),
                                      Batch::load_aligned(r.y.data()),
                                      Batch::load_aligned(r.sigma0.data()),
                                      Batch::load_aligned(r.cmd.data()),
                                      Batch::load_aligned(r.pin.data()),
                                      act < r.pass.lower || act > r.pass.upper,
                                      std::span<const Batch>(r.psig_b)};
  const auto want = r.acc->add(sample);
  if (!lane::Ops<Batch>::any(want)) return;
  for (std::size_t l = 0; l < W; ++l) {
    if (!r.active[l] || !lane::Ops<Batch>::get(want, l)) continue;
    LaneCase& c = *r.cases[l];
    to_case_input(r, l);
    gather_state(r, l);  // (the step's start gathers it only for per-lane work)
    r.acc->store_aux(c.aux(t, r.lane_state(l, n)), l);
  }
}

template <class Batch>
void LaneEnsemble<Batch>::end_lane(std::size_t l, Run& r) const {
  r.active[l] = false;
  if (s_.lane_metrics && l < s_.real) r.metrics[l] = r.acc->finish(l);
}

/// The W lanes' steps for step_loop (step_loop.h).
template <class Batch>
struct LaneEnsemble<Batch>::Steps {
  const LaneEnsemble& e;
  Run& r;
  const std::atomic<bool>* cancel;
  std::int64_t k_last = 0;  ///< the last step accounted, at t_last
  double t_last = 0.0;

  void begin(std::int64_t k, double t) {
    r.pass.plant_output(t, r.x.data(), r.y.data());  // (no feedthrough: u is not read)
    e.begin_step(k, t, r);
  }
  void first_stage(double t) { e.derivatives(t, r.x.data(), r.k1.data(), r); }
  bool account(std::int64_t k, double t, bool last) {
    const std::size_t n = z(e.s_.n_states);
    k_last = k, t_last = t;
    if (e.s_.lane_metrics) e.account_lanes(t, r);
    // The cancel flag, as the scalar run reads it: every 1024 steps, not at the last.
    const bool check_cancel = cancel && !last && (k & 1023) == 0;
    bool any = false;
    for (std::size_t l = 0; l < W; ++l) {
      if (!r.active[l]) continue;
      LaneCase& c = *r.cases[l];
      if (!e.s_.lane_metrics) {
        const LaneCase::Signals& sig = c.signals();
        for (std::size_t i = 0; i < z(e.s_.n_act_out); ++i) sig.act_out[i] = r.act[i * W + l];
        e.to_case_input(r, l);
        c.account(k, t, r.lane_state(l, n));
      }
      if (check_cancel) {
        c.progress(k, t);  // the last step accounted, as the scalar run's
        if (c.interrupted(k, t, cancel)) e.end_lane(l, r);
      }
      any |= r.active[l];
    }
    return any;
  }
  bool step(std::int64_t k, double t, double h) {
    e.step(t, h, r);
    e.check_divergence(t, k, r);
    bool any = false;
    for (const bool a : r.active) any |= a;
    return any;
  }
};

template <class Batch>
std::vector<RunResult> LaneEnsemble<Batch>::run(const std::atomic<bool>* cancel) const {
  const std::size_t n = z(s_.n_states);
  Run r;
  r.pass.filters.reserve(s_.filters.size());
  for (const Simulator* sim : s_.cases)
    r.cases.push_back(std::make_unique<LaneCase>(*sim, !s_.lane_metrics));
  for (auto* v : {&r.x, &r.k1}) v->assign(n * W, 0.0);
  r.cmd.assign(z(s_.n_cmd) * W, 0.0);
  r.fout.assign(n_fout_ * W, 0.0);
  r.act.assign(z(s_.n_act_out) * W, 0.0);
  for (auto* v : {&r.pin, &r.pdrive}) v->assign(z(s_.n_plant_in) * W, 0.0);
  r.y.assign(z(s_.n_y) * W, 0.0);
  r.xs.assign(n * W, 0.0);
  for (auto* v : {&r.xc, &r.dxc}) v->assign(z(s_.n_controller), 0.0);
  r.memory.assign(z(s_.n_memory) * W, 0.0);
  r.gains.assign(z(s_.n_gains) * W, 0.0);
  for (auto* v : {&r.noise, &r.dout, &r.mref}) v->assign(z(s_.n_meas) * W, 0.0);
  r.sigma0.assign(W, 0.0);
  for (auto* v : {&r.sigma, &r.refs}) v->assign(z(s_.n_sigma) * W, 0.0);
  r.meas.assign(std::max(z(s_.n_sigma), z(s_.n_meas)) * W, 0.0);
  if (s_.lane_metrics) {
    r.psig.assign(z(s_.n_plant_signals) * W, 0.0);
    r.psig_b.assign(z(s_.n_plant_signals), Batch(0.0));
    r.acc.emplace(s_.cases[0]->settings(), lanes_of(s_.reach_band), lanes_of(s_.exceed_band),
                  s_.aux_names, s_.plant_metrics, z(s_.n_plant_signals));
  }
  r.active.fill(true);
  for (std::size_t l = 0; l < W; ++l) {
    double* xl = r.lane_state(l, n);
    r.cases[l]->initial_state(xl);
    for (std::size_t i = 0; i < n; ++i) r.x[i * W + l] = xl[i];
  }
  make_pass(r);
  Steps steps{*this, r, cancel};
  step_loop(steps, s_.t0, s_.h, s_.steps);
  std::vector<RunResult> out;
  if (s_.lane_metrics) r.acc->lane_spectra(r.active, s_.real);  // of the lanes that ran to t_end
  for (std::size_t l = 0; l < s_.real; ++l) {
    if (!s_.lane_metrics) {
      out.push_back(r.cases[l]->finish());
      continue;
    }
    if (r.active[l]) {
      r.cases[l]->progress(steps.k_last, steps.t_last);
      end_lane(l, r);
    }
    out.push_back(r.cases[l]->finish(std::move(r.metrics[l])));
  }
  return out;
}

template <LaneArch Arch>
std::unique_ptr<const Ensemble> make_lane_ensemble(EnsembleSetup setup) {
  return std::make_unique<LaneEnsemble<typename LaneBatch<Arch>::type>>(std::move(setup), Arch);
}

}  // namespace vsclab::detail

#include "ensemble_measure.h"  // begin_step, measure_lanes, lane_sample
