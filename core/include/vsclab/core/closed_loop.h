#pragma once
/// \file closed_loop.h
/// The components of one closed loop, as the simulator takes them, and the parameters of the
/// controller's slot in the loop (how it is sampled), which belong to the loop, not to the law.

#include <memory>
#include <vector>

#include "vsclab/core/actuator.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/params.h"
#include "vsclab/core/plant.h"
#include "vsclab/core/saturation.h"
#include "vsclab/core/sensor.h"

namespace vsclab {

/// The controller's slot: the keys of a `controller` table that are not the law's parameters.
/// `vsclab describe <controller>` lists them after the law's own.
struct ControllerSlotParams {
  double sample_period_s = 0.0;  ///< sample period T_c [s]; 0: every integration step
  static const ParamSchema<ControllerSlotParams>& schema();
};

/// The components of the loop. The actuator is required (use ideal_gain for none).
struct ClosedLoop {
  std::shared_ptr<const Plant> plant;
  std::shared_ptr<const Actuator> actuator;
  std::vector<std::shared_ptr<const Filter>> filters;
  std::shared_ptr<const Controller> controller;
  ControllerSlotParams controller_slot;  ///< how the controller is sampled
  Saturation saturation;
  Sensor sensor;
};

}  // namespace vsclab
