#pragma once
/// \file tune_command.h
/// `vsclab tune` (private to vsclab_studies): the options of `run`, the tuning of every [[tune]]
/// section of the study (tuning.h), a line per tune and the exit code.

#include "cli/run_command.h"
#include "vsclab/core/catalog.h"

namespace vsclab {

/// Runs the command (its options, parsed in cli.cpp, in `args`): 0 (every tune found a feasible
/// design), 1 (one did not) or 130 (interrupted: run again to resume). Throws ConfigError for a bad
/// study or [[tune]]. Under mpirun (`transport`) the processes share each batch (search_command.h).
int tune_command(const RunArgs& args, const Catalog& catalog, const TransportFactory& transport,
                 int* argc, char*** argv);

}  // namespace vsclab
