#pragma once
/// \file ensemble_setup.h
/// (internal) What the ensemble engine (ensemble_engine.h, compiled per instruction set) is
/// given by ensemble.cpp: the W cases (padded), their lane blocks, and the layout and time grid
/// they share. Each run makes one LaneCase per lane (lane_case.h): the run's mutable part.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fixed_steppers.h"
#include "lane_case.h"
#include "vsclab/core/ensemble.h"
#include "vsclab/core/lanes.h"
#include "vsclab/core/metrics.h"
#include "vsclab/core/sensor.h"

namespace vsclab::detail {

/// A law's scheduled parameter on the lanes (gain_schedule.h): entry `gain` of the laws'
/// schedulable parameters follows `signal` (kScheduleTime, kScheduleReference or the index of
/// the plant's scheduling signal) through each lane's table of `n` knots, its knots and values
/// as lane arrays (knot i of lane l at [i * W + l]).
struct LaneSchedule {
  std::size_t gain = 0, n = 0;
  int signal = 0;
  std::vector<double> knots, values;
};

struct EnsembleSetup {
  std::vector<const Simulator*> cases;  ///< W of them: the real ones, then copies of the last
  std::size_t real = 0;                 ///< how many are real
  std::vector<std::unique_ptr<const LaneBlock>> filters;
  std::unique_ptr<const LaneBlock> actuator, plant;
  /// The laws' lane sample, or null: each lane's law sampled on its own. Only for laws whose
  /// continuous states (if any) have their derivatives on the lanes, sampled with the same
  /// period in every lane; `n_gains` scheduled values
  /// per lane (0: no lane has a schedule). `on_measurement`: laws on the measurement and the
  /// reference (their first n_sigma channels), not on σ.
  std::unique_ptr<const LaneController> controller;
  int n_sigma = 0, n_memory = 0, n_gains = 0;
  bool on_measurement = false;
  double period_s = 0.0;  ///< the laws' sample period
  // The layout (every case's Chain: [plant | actuator | filter 1 … n | controller]) and sizes.
  int n_states = 0, off_actuator = 0, off_controller = 0, n_controller = 0;
  std::vector<int> off_filters, filter_outputs;
  int n_cmd = 0, n_act_out = 0, n_plant_in = 0, n_y = 0, n_plant_signals = 0;
  bool input_disturbance = false;
  // The time grid and the stepper.
  StepperKind stepper = StepperKind::Rk4;
  double t0 = 0.0, h = 0.0;
  std::int64_t steps = 0;
  std::vector<double> sat_lower, sat_upper, limit;  ///< per lane: saturation, divergence limit
  /// The metrics accumulated on the lanes (the cases' metric settings agree), with each lane's
  /// reaching and exceedance bands; otherwise each case accumulates its own.
  bool lane_metrics = false;
  std::vector<double> reach_band, exceed_band;
  /// The measurement and σ on the lanes after the first step (no call per lane): a lane sample
  /// of laws on σ (y_m,0 − r_0, or the lanes' surface) or on the measurement and the references
  /// (scheduled parameters only through `schedules`), the metrics on the lanes, and a sensor that
  /// measures its channels every `sensor_every` steps, their noise held for `noise_every` steps
  /// (0: a new sample at every measurement), both the same in every lane and measured channel.
  /// `noise_free`: no lane's sensor adds noise. `ctrl_every`: the laws' sample period in steps.
  /// `varying_refs`: some lane's reference is not constant, so each lane's case gives its r(t)
  /// at every step (LaneCase::references).
  bool lane_measure = false, noise_free = false, varying_refs = false;
  std::int64_t noise_every = 0, sensor_every = 1, ctrl_every = 1;
  /// With lane_measure and n_gains > 0: the laws' scheduled parameters, in the order the
  /// scalar run applies them, and `gains0`, each lane's law's own values of its schedulable
  /// parameters (a lane array of n_gains values), which the unscheduled ones keep.
  std::vector<LaneSchedule> schedules;
  std::vector<double> gains0;
  /// With lane_measure: the channels measured on the lanes, `n_meas` (1, or with a surface the
  /// plant's outputs), every one on channel 0's clock; the lanes' surface (null:
  /// σ = y_m,0 − r_0).
  int n_meas = 1;
  std::unique_ptr<const LaneSurface> surface;
  /// With lane_measure, per lane: 1 where the sensor is exact (Sensor::exact(): its reading is
  /// the output itself) and 0 elsewhere; and a lane array of each measured channel's
  /// quantization step (0: none); `quantized`: some lane's step is positive.
  std::vector<double> sensor_exact, quant_step;
  bool quantized = false;
  /// With lane_measure, each lane's noise draw of each measured channel ([c · W + l]:
  /// Sensor::noise_draw), which the engine draws from at the channel's noise sample numbers.
  std::vector<Sensor::NoiseDraw> noise_draws;
  /// With lane_measure, per lane: 1 where the loop has output disturbances (the sensor reads
  /// y + d(t), its case giving d(t): LaneCase::output_disturbances), 0 elsewhere;
  /// `output_disturbed`: some lane has them.
  std::vector<double> dout_lane;
  bool output_disturbed = false;
  /// The sources evaluated on the lanes (Source::make_lanes), once for all W lanes instead of
  /// by each lane's case: `d_in`, one per plant input, when every lane's input disturbance has a
  /// lane path on every input (empty: LaneCase::disturb_input in each lane); with lane_measure,
  /// `d_out`, one per measured channel, when every lane's output disturbances have one (empty:
  /// LaneCase::output_disturbances), and `refs`, where some lane's reference varies and every
  /// lane's references have one (empty: LaneCase::references): one source whose r, ṙ and r̈ are
  /// channels 0, 1 and 2 (`refs_derivatives`, closed_loop.h), or one per measured channel.
  std::vector<std::unique_ptr<const LaneSource>> d_in, d_out, refs;
  bool refs_derivatives = false;
  /// The plant's aux names and metrics, read here (in baseline code: their virtual calls in a
  /// lane unit would emit the inline defaults with its instruction set).
  std::vector<std::string> aux_names;
  std::vector<PlantMetric> plant_metrics;
};

/// The engine for `setup` on Arch: defined in ensemble_engine.h, instantiated per architecture
/// (lanes_instances.inc).
template <LaneArch Arch>
std::unique_ptr<const Ensemble> make_lane_ensemble(EnsembleSetup setup);

}  // namespace vsclab::detail
