#pragma once
/// \file loop_builder.h
/// A resolved run (RunConfig) made into its closed loop and its simulator. Each component is
/// built on its own, so that a component's own check (a ParamError from its constructor, or a
/// cross-field rule of its parameters) is reported where that key of that component was set:
/// `<where>: run "<name>", <part> (<type>): <key> = <value> <rule>`.

#include "vsclab/core/catalog.h"
#include "vsclab/core/closed_loop.h"
#include "vsclab/core/simulator.h"
#include "vsclab/studies/study_config.h"

namespace vsclab {

/// Builds the loop of one run from its configuration (throws ConfigError at the key's location).
ClosedLoop build_loop(const RunConfig& run, const Catalog& catalog);

/// Builds the loop and its simulator. The simulator's own checks (periods that are not multiples
/// of the step, an evaluation window outside the run) name the table of the key ("run",
/// "controller", "sensor") and are reported at the location of that key of the run's settings,
/// controller slot or sensor.
Simulator build_simulator(const RunConfig& run, const Catalog& catalog);

}  // namespace vsclab
