#pragma once
/// \file search_command.h
/// (private to vsclab_studies) What `vsclab tune` and `vsclab falsify` share around their
/// search: they run on every hardware thread unless -j says otherwise (under mpirun: the node's
/// threads divided among its processes), stop cleanly on SIGINT/SIGTERM, write into
/// results/<study file's stem>_<suffix> by default, and resume from their journals when run
/// again into the same folder.
///
/// Under mpirun every process runs the whole search — the study, the optimiser with its seed,
/// the validation — and each batch of designs or scenarios is shared among the processes like
/// a sweep's runs (process_share.h); the batch's records are gathered and broadcast, so every
/// process's optimiser takes its next decisions from the same results and the processes stay in
/// lockstep (tuning_batch.cpp checks it at every batch). Only rank 0 writes the result files
/// and prints; the files are the bytes of the threaded run's, the journals apart.

#include <exception>
#include <filesystem>
#include <memory>
#include <string_view>

#include "cli/run_command.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/run_options.h"
#include "vsclab/studies/transport.h"

namespace vsclab {

/// The options, the processes and the output folder of one search command.
struct SearchSetup {
  std::unique_ptr<CaseTransport> transport;  ///< nullptr: this process alone
  RunOptions options;                        ///< options.transport: the above
  std::filesystem::path study;
  std::filesystem::path out;
  bool rank0() const { return !transport || transport->rank() == 0; }
};

/// Starts the processes' transport (`make_transport`, none if empty or not under an MPI
/// launcher), builds the options from the command line, installs the stop signals and resolves
/// the output folder.
SearchSetup prepare_search(const RunArgs& args, std::string_view out_suffix,
                           const TransportFactory& make_transport, int* argc, char*** argv);

/// Under several processes: prints `e` and aborts the MPI job with code 1; else returns.
void fail_search_job(SearchSetup& s, const std::exception& e);

/// Runs `search()` (the whole search and its outputs); under mpirun with several processes, an
/// error other than bad input (which every process finds alike) ends the job with exit code 1,
/// since the other processes would wait for this one.
template <class F>
auto run_search(SearchSetup& s, F&& search) {
  try {
    return search();
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    fail_search_job(s, e);
    throw;
  }
}

/// The line on stderr of an interrupted search, on rank 0 (what resumes: `what`, from the
/// journals in `out`); returns the exit code 130.
int report_search_interrupted(const SearchSetup& s, std::string_view what);

}  // namespace vsclab
