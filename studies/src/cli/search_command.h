#pragma once
/// \file search_command.h
/// (private to vsclab_studies) What `vsclab tune` and `vsclab falsify` share around their
/// search: both run in one process (their threads share each batch of designs or scenarios), on
/// every hardware thread unless -j says otherwise, stop cleanly on SIGINT/SIGTERM, write into
/// results/<study file's stem>_<suffix> by default, and resume from their journals when run
/// again into the same folder.

#include <filesystem>
#include <string_view>

#include "cli/run_command.h"
#include "vsclab/studies/run_options.h"

namespace vsclab {

/// The options and the output folder of one search command.
struct SearchSetup {
  RunOptions options;
  std::filesystem::path study;
  std::filesystem::path out;
};

/// Refuses to run under mpirun (std::runtime_error naming `vsclab <command>`), builds the
/// options from the command line, installs the stop signals and resolves the output folder.
SearchSetup prepare_search(const RunArgs& args, std::string_view command,
                           std::string_view out_suffix);

/// The line on stderr of an interrupted search (what resumes: `what`, from the journals in
/// `out`); returns the exit code 130.
int report_search_interrupted(const std::filesystem::path& out, std::string_view what);

}  // namespace vsclab
