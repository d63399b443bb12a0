#pragma once
/// \file closed_loop.h
/// The components of one closed loop, as the simulator takes them, and the parameters of the
/// controller's slot in the loop (how it is sampled), which belong to the loop, not to the law.

#include <memory>
#include <vector>

#include "vsclab/core/actuator.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/gain_schedule.h"
#include "vsclab/core/params.h"
#include "vsclab/core/plant.h"
#include "vsclab/core/saturation.h"
#include "vsclab/core/sensor.h"
#include "vsclab/core/source.h"
#include "vsclab/core/surface.h"

namespace vsclab {

/// The controller's slot: the keys of a `controller` table that are not the law's parameters.
/// `vsclab describe <controller>` lists them after the law's own.
struct ControllerSlotParams {
  double sample_period_s = 0.0;  ///< sample period T_c [s]; 0: every integration step
  static const ParamSchema<ControllerSlotParams>& schema();
};

/// The components of the loop. The actuator is required (use ideal_gain for none).
///
///   r(t) ──► surface σ = S(y_m, r) ──► controller ──► filters ─► actuator ─► saturation ─(+
///   d_in)─► plant
///                    ▲                                                                         │
///                    └──────────── sensor (per channel) ◄──────────────────────── (+ d_out) ◄── y
///
/// The reference r has one entry per measured channel (plant output): with no source, the
/// constant RunSettings::reference on channel 0 and 0 on the others; with one source, its value
/// and its derivatives (r_i = r^(i): the phase-variable form, y = (x, ẋ, …)); with one source
/// per channel, each channel's own. A disturbance list has no entry (none), one (every channel)
/// or one per channel: plant inputs for `input_disturbance`, plant outputs for
/// `output_disturbance`.
struct ClosedLoop {
  std::shared_ptr<const Plant> plant;
  std::shared_ptr<const Actuator> actuator;
  std::vector<std::shared_ptr<const Filter>> filters;
  std::shared_ptr<const Controller> controller;
  ControllerSlotParams controller_slot;  ///< how the controller is sampled
  /// Schedules of the controller's parameters (gain_schedule.h), each on one of its
  /// schedulable_parameters(), at most one per parameter; none: the law's own values.
  std::vector<GainSchedule> controller_schedules;
  /// The slot's sliding variable (surface.h); null: σ = y_m,0 − r_0. Only for a controller
  /// that acts on σ (ControllerInput::SlidingVariable).
  std::shared_ptr<const Surface> surface;
  Saturation saturation;
  Sensor sensor;
  std::vector<std::shared_ptr<const Source>> reference;
  /// d_in(t), added to the plant input after the saturation (a matched disturbance).
  std::vector<std::shared_ptr<const Source>> input_disturbance;
  /// d_out(t), added to the plant output before the sensor (the metrics use the output itself).
  std::vector<std::shared_ptr<const Source>> output_disturbance;
};

}  // namespace vsclab
