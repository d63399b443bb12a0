#pragma once
/// \file run_resolver.h
/// A run's layers resolved into its RunConfig through the schemas: the run settings (the
/// top-level keys), plant, actuator, filters, controller (the law's keys and the controller
/// slot's, both from the `controller` table), sensor and saturation. Every key is coerced and
/// range-checked by its schema, and its location is that of the layer that set it.

#include "study/study_file.h"
#include "vsclab/core/catalog.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// Throws ConfigError at the location of the offending key.
RunConfig resolve_run(const RunSource& source, const Catalog& catalog);

}  // namespace vsclab::loader
