#pragma once
/// \file run_command.h
/// `vsclab run` (alias `sweep`), private to vsclab_studies: loads the study with its --set
/// overrides, runs it on the threads (and the processes of the transport), stops cleanly on
/// SIGINT/SIGTERM, and turns the outcome into the lines on the terminal and the exit code.

#include <string>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/studies/cli.h"

namespace vsclab {

/// The options of `run` as given on the command line.
struct RunArgs {
  std::string study_file;
  std::string out_dir;            ///< "" : results/<study name>
  std::vector<std::string> sets;  ///< --set KEY=VALUE, in order
  bool no_plots = false;
  bool no_ensemble = false;
  bool quiet = false;
  bool fresh = false;
  int threads = -1;  ///< -j; <= 0: the hardware threads shared among the node's processes
};

/// Runs the command; returns 0 (every run ok), 1 (a run failed) or 130 (interrupted). Throws
/// ConfigError for a bad study and std::exception for other errors (the caller prints them).
int run_command(const RunArgs& args, const Catalog& catalog, const TransportFactory& transport,
                int* argc, char*** argv);

}  // namespace vsclab
