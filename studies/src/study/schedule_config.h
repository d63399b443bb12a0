#pragma once
/// \file schedule_config.h
/// A real parameter given as a gain schedule (gain_schedule.h) in a component's table:
///
///   V = { schedule = "speed", knots = [27.8, 62.5, 97.2], values = [600.0, 700.0, 800.0] }
///
/// Over a run's layers each of `schedule`, `knots` and `values` replaces the one below it, and
/// `values` may also be a table of single values by number, from 1: { "2" = 750.0 } (what a
/// sweep or a design variable sets through the run key "controller.V.values.2"). Every value is
/// checked against the parameter's range, as a number in its place would be.

#include <toml++/toml.h>

#include <string>

#include "study/layer.h"
#include "vsclab/core/gain_schedule.h"
#include "vsclab/core/params.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// Reads the schedule table `t` of the real parameter `spec` (of `component`) into `into`,
/// over what a lower layer gave there. Throws ConfigError at the offending key.
void read_schedule(const Layer& l, const toml::table& t, const ParamSpec& spec,
                   const std::string& component, const std::string& context, GainSchedule& into);

/// Once every layer is read: each schedule of `c` complete (a signal, two knots or more, one
/// value per knot, knots strictly increasing), else a ConfigError at its key; and the
/// effective entries of each scheduled key (study_config.h: the schedule in words, and
/// "<key>.values.<i>").
void finish_schedules(ComponentConfig& c, const std::string& context);

/// "schedule on speed: knots [27.8, 97.2], values [600, 800]".
std::string schedule_text(const GainSchedule& s);

}  // namespace vsclab::loader
