#pragma once
/// \file sweep_cases.h
/// The cases of the sweeps as typed override layers. Case c of a sweep is a run generated from
/// base run b = c / (G·D) whose own layer sets the grid point's values (copies of the grid's TOML
/// values) and the draw's random values (toml::value<double>, or <int64_t> for `integers`) at
/// their dotted keys; a `filterN.<key>` value sets a key of the N-th filter of the base run's
/// chain, which the case's layer repeats whole (a `filters` array of tables). No case is written
/// as text and parsed again.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "study/study_file.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// A run of the file (a base run) as it is run.
using ResolveRun = std::function<RunConfig(const std::string& name)>;

/// Reads every [[sweep]] of `file` and adds its cases to `file` as generated runs. The random
/// values come from the study `seed`; `resolve` gives the base runs the cases need (the values
/// of relative random keys, the filter chains of filterN keys).
std::vector<SweepConfig> read_sweeps(StudyFile& file, std::uint64_t seed,
                                     const ResolveRun& resolve);

}  // namespace vsclab::loader
