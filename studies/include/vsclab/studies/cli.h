#pragma once
/// \file cli.h
/// The vsclab command line as a library function. A program that links its own components
/// gets the whole CLI — `run` (alias `sweep`), `analyze`, `list`, `describe`, `--set`, `-j`,
/// `--plugin`, `--fresh`, a clean stop on SIGINT/SIGTERM and the exit codes — in one line:
/// \code
///   int main(int argc, char** argv) { return vsclab::cli_main(argc, argv, {register_mine}); }
/// \endcode
/// Exit codes: 0 success; 1 a run failed (or an I/O error); 2 bad input (study file, --set,
/// names, plug-ins, command line); 130 interrupted (run the same command again to resume).
/// The library does not depend on MPI: the `vsclab` program passes an MPI transport factory.

#include <functional>
#include <memory>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/studies/transport.h"

namespace vsclab {

/// Adds a program's own components to the catalog (as the libraries' register functions do).
using RegisterFunction = std::function<void(Catalog&)>;

/// Called by `run` once the study is loaded, with main's argc and argv (MPI_Init takes them):
/// the processes to share the runs with, or nullptr to run in this process alone.
using TransportFactory = std::function<std::unique_ptr<CaseTransport>(int* argc, char*** argv)>;

/// The origin (Registry::Entry::origin) of the components a program registers through
/// cli_main: `list` marks them "[linked]", `describe` prints "(controller, linked)".
inline constexpr const char* kLinkedOrigin = "linked";

struct CliOptions {
  /// Called in order on the built-in catalog, before any plug-in is loaded.
  std::vector<RegisterFunction> components;
  /// Empty: every study runs in this process alone.
  TransportFactory transport;
};

/// Parses the command line and runs the command; returns the exit code (see above). Messages go
/// to stdout and stderr; nothing is thrown.
int cli_main(int argc, char** argv, const CliOptions& options);

/// The same with the program's components only.
int cli_main(int argc, char** argv, std::vector<RegisterFunction> components = {});

}  // namespace vsclab
