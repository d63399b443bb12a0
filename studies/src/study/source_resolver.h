#pragma once
/// \file source_resolver.h
/// A run's signal sources resolved through the source schemas: the reference and the input and
/// output disturbances (closed_loop.h). Each is given, in the highest layer that decides it, as
///   - a number: for `reference`, the constant RunSettings::reference (read with the settings,
///     no source); for a disturbance, a constant source;
///   - a source table `{ type = "sine", ... }`, merged over the layers like a component table
///     (a table without `type`, such as `--set all.reference.amplitude=2`, sets parameters of the
///     source in effect); a `sum` takes `terms = [...]`, each a number or a source table;
///   - a list with one entry per channel, each a number (a constant source) or a source table.

#include "study/study_file.h"
#include "vsclab/core/catalog.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// Fills RunConfig::reference, input_disturbance and output_disturbance (left empty where the
/// run gives none, or a number for the reference). Throws ConfigError at the offending key.
void resolve_sources(const RunSource& source, const Catalog& catalog, RunConfig& run);

}  // namespace vsclab::loader
