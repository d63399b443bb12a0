#pragma once
/// \file falsify_command.h
/// `vsclab falsify` (private to vsclab_studies): the options of `tune`, the worst-case search of
/// every [[falsify]] section of the study (falsify.h), a line per section and the exit code.

#include "cli/run_command.h"
#include "vsclab/core/catalog.h"

namespace vsclab {

/// Runs the command (its options, parsed in cli.cpp, in `args`): 0, or 130 (interrupted: run again
/// to resume). Throws ConfigError for a bad study or
/// [[falsify]]. Under mpirun (`transport`) the processes share each batch (search_command.h).
int falsify_command(const RunArgs& args, const Catalog& catalog, const TransportFactory& transport,
                    int* argc, char*** argv);

}  // namespace vsclab
