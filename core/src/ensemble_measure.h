#pragma once
/// \file ensemble_measure.h
/// (internal) The ensemble engine's start of a step (ensemble_engine.h, which includes this file
/// at its end): the references, the sensor, σ, the scheduled parameters and the controller's
/// sample of the W lanes, on the lanes (measure_lanes, with the sensor's reading of
/// lane_sensor.h and the gains of lane_gains.h) or per lane through each lane's case
/// (begin_step), and the laws' one lane sample after a per-lane measurement (lane_sample).

#include <cstddef>
#include <cstdint>

#include "lane_gains.h"
#include "lane_sensor.h"

namespace vsclab::detail {

template <class Batch>
void LaneEnsemble<Batch>::begin_step(std::int64_t k, double t, Run& r) const {
  if (s_.lane_measure && k > 0) return measure_lanes(k, t, r);
  const std::size_t n = z(s_.n_states), off_c = z(s_.off_controller), nc = z(s_.n_controller);
  bool due = false;
  for (std::size_t l = 0; l < W; ++l) {
    if (!r.active[l]) continue;
    LaneCase& c = *r.cases[l];
    const LaneCase::Signals& sig = c.signals();
    to_case(r, l);
    double* xl = r.lane_state(l, n);
    if (!s_.controller) {
      c.begin_step(k, t, xl);
    } else if ((due = c.measure(k, t))) {
      if (k == 0)
        c.sample(k, t, xl);  // the law's reset from its first sample, then that sample
      else
        c.controller_inputs(t);
    }
    // The controller's first sample sets its states in the stacked state.
    for (std::size_t i = 0; i < nc; ++i) r.x[(off_c + i) * W + l] = xl[off_c + i];
    for (std::size_t i = 0; i < z(s_.n_cmd); ++i) r.cmd[i * W + l] = sig.cmd[i];
    if (s_.lane_measure)  // then measure_lanes() keeps them
      for (std::size_t c = 0; c < z(s_.n_meas); ++c) {
        r.mref[c * W + l] = sig.ref[c];
        r.meas[c * W + l] = sig.y_meas[c];
      }
    // A lane sample of laws with states: their observer reads the held measurement every step.
    if (s_.controller && nc > 0)
      for (std::size_t i = 0; i < z(s_.n_sigma); ++i) {
        r.meas[i * W + l] = sig.y_meas[i];
        r.refs[i * W + l] = sig.ref[i];
      }
  }
  if (due) lane_sample(k, r);  // every lane samples at the same steps (one period)
}

template <class Batch>
void LaneEnsemble<Batch>::measure_lanes(std::int64_t k, double t, Run& r) const {
  // One channel (no surface) with its count known to the compiler: the loops below fold away.
  if (s_.n_meas == 1) return measure_lanes_n<1>(k, t, r);
  measure_lanes_n<0>(k, t, r);
}

template <class Batch>
template <std::size_t NM>
void LaneEnsemble<Batch>::measure_lanes_n(std::int64_t k, double t, Run& r) const {
  const std::size_t nm = NM > 0 ? NM : z(s_.n_meas);
  if (s_.varying_refs && !s_.refs.empty()) {  // r(t) on the lanes (fill_reference's channels)
    double* mref = r.mref.data();
    if (s_.refs_derivatives)
      s_.refs[0]->evaluate(t, mref, nm > 1 ? mref + W : nullptr, nm > 2 ? mref + 2 * W : nullptr);
    else
      for (std::size_t c = 0; c < nm; ++c) s_.refs[c]->evaluate(t, mref + c * W, nullptr, nullptr);
  } else if (s_.varying_refs) {  // r(t) of each lane, which σ and the metrics read
    for (std::size_t l = 0; l < W; ++l) {
      if (!r.active[l]) continue;
      const double* ref = r.cases[l]->references(t);
      for (std::size_t c = 0; c < nm; ++c) r.mref[c * W + l] = ref[c];
    }
  }
  // As ChannelClock::tick: the channels measured every sensor_every steps, their noise sample
  // number j that of the held noise (k / noise_every) or of the measurement (no division when
  // 1).
  const bool measured = s_.sensor_every == 1 || k % s_.sensor_every == 0;
  if (measured && !s_.noise_free) {
    const std::int64_t j = s_.noise_every > 0 ? k / s_.noise_every : k / s_.sensor_every;
    for (std::size_t l = 0; l < W && j != r.noise_j; ++l)
      if (r.active[l])
        for (std::size_t c = 0; c < nm; ++c)
          r.noise[c * W + l] = s_.noise_draws[c * W + l](static_cast<std::uint64_t>(j));
    r.noise_j = j;
  }
  const bool states = s_.n_controller > 0;  // their observer reads the measurement every step
  const bool due = s_.ctrl_every == 1 || k % s_.ctrl_every == 0;
  // The reading (lane_sensor.h), held in r.meas for the steps that read it; y_meas: channel 0's.
  Batch y_meas;
  if (measured && (due || states || s_.sensor_every > 1)) {
    if (!s_.d_out.empty())  // d(t) on the lanes (every lane has them)
      for (std::size_t c = 0; c < nm; ++c)
        s_.d_out[c]->evaluate(t, r.dout.data() + c * W, nullptr, nullptr);
    else if (s_.output_disturbed)  // y + d(t) where a lane's loop has one (Simulator's sense)
      for (std::size_t l = 0; l < W; ++l) {
        if (!r.active[l] || s_.dout_lane[l] == 0.0) continue;
        const double* d = r.cases[l]->output_disturbances(t);
        for (std::size_t c = 0; c < nm; ++c) r.dout[c * W + l] = d[c];
      }
    const auto disturbed = lanes_of(s_.dout_lane) != 0.0;
    for (std::size_t c = 0; c < nm; ++c) {
      Batch y = Batch::load_aligned(r.y.data() + c * W);
      if (s_.output_disturbed)
        y = xsimd::select(disturbed, y + Batch::load_aligned(r.dout.data() + c * W), y);
      const Batch m = lane_reading(s_, c, y, Batch::load_aligned(r.noise.data() + c * W));
      m.store_aligned(r.meas.data() + c * W);
      if (c == 0) y_meas = m;
    }
  } else {
    y_meas = Batch::load_aligned(r.meas.data());
  }
  if (!due) return;
  LaneSampleInputs in;
  in.period_s = s_.period_s;
  if (s_.n_gains > 0) lane_gains<Batch>(s_, t, r.mref.data(), r.gains.data());
  in.gains = s_.n_gains > 0 ? r.gains.data() : nullptr;
  if (states) in.states = r.x.data() + z(s_.off_controller) * W;
  if (s_.on_measurement) {
    in.measured = r.meas.data();
    in.reference = r.mref.data();
  } else {  // σ: the surface's, or y_m,0 − r_0 (sliding_variable)
    if (s_.surface)
      s_.surface->evaluate(r.meas.data(), r.mref.data(), r.sigma.data());
    else
      (y_meas - Batch::load_aligned(r.mref.data())).store_aligned(r.sigma.data());
    in.sigma = r.sigma.data();
  }
  s_.controller->sample(in, r.memory.data(), r.cmd.data());
}

template <class Batch>
void LaneEnsemble<Batch>::lane_sample(std::int64_t k, Run& r) const {
  const std::size_t nm = z(s_.n_memory), ns = z(s_.n_sigma), ng = z(s_.n_gains);
  for (std::size_t l = 0; l < W; ++l) {
    if (!r.active[l]) continue;
    const LaneCase::Signals& sig = r.cases[l]->signals();
    if (k == 0) {  // the memory each lane's law set at its first sample
      for (std::size_t i = 0; i < nm; ++i) r.memory[i * W + l] = sig.memory[i];
      continue;
    }
    for (std::size_t i = 0; i < ns; ++i) {
      if (!s_.on_measurement) {
        r.sigma[i * W + l] = sig.sigma[i];
      } else if (s_.n_controller == 0) {  // (with states, begin_step holds them every step)
        r.meas[i * W + l] = sig.y_meas[i];
        r.refs[i * W + l] = sig.ref[i];
      }
    }
    for (std::size_t i = 0; i < ng; ++i) r.gains[i * W + l] = sig.gains[i];
  }
  if (k == 0) return;
  LaneSampleInputs in;
  in.sigma = r.sigma.data();
  in.measured = r.meas.data();
  in.reference = r.refs.data();
  in.gains = ng > 0 ? r.gains.data() : nullptr;
  if (s_.n_controller > 0) in.states = r.x.data() + z(s_.off_controller) * W;
  in.period_s = s_.period_s;
  s_.controller->sample(in, r.memory.data(), r.cmd.data());
  for (std::size_t l = 0; l < W; ++l)
    if (r.active[l])
      for (std::size_t i = 0; i < z(s_.n_cmd); ++i) r.cases[l]->signals().cmd[i] = r.cmd[i * W + l];
}

}  // namespace vsclab::detail
