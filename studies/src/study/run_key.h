#pragma once
/// \file run_key.h
/// A run key as sweeps name it: "step_s" (a run setting), "plant.kc0_N_per_m", "actuator.<key>",
/// "controller.V", "sensor.seed", "saturation.upper", "filterN.<key>" — a parameter of the
/// N-th filter of the chain, numbered from 1 as in Bode figures —, "controller.surface.<key>",
/// and "reference.<key>", "disturbance.input.<key>", "disturbance.output.<key>" — a parameter
/// of the run's single source there.

#include <cstddef>
#include <string>
#include <string_view>

#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// N for "filterN" (N >= 1), else 0.
std::size_t filter_index(std::string_view head);

/// N if `key` is "filterN.<rest>", else 0.
std::size_t filter_of_key(std::string_view key);

/// The effective value of a run key in a resolved run, null if the run has no such key.
const ParamValue* effective_value(const RunConfig& rc, const std::string& key);

}  // namespace vsclab::loader
