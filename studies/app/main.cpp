// vsclab: the command-line front end (vsclab/studies/cli.h), with MPI when built with it: under
// mpirun (or another MPI launcher) `vsclab run` shares a study's runs among the processes.

#include <memory>

#include "vsclab/studies/cli.h"
#ifdef VSCLAB_WITH_MPI
#include "mpi_transport.h"
#endif

int main(int argc, char** argv) {
  vsclab::CliOptions options;
#ifdef VSCLAB_WITH_MPI
  options.transport = [](int* c, char*** v) -> std::unique_ptr<vsclab::CaseTransport> {
    if (!vsclab::launched_by_mpi()) return nullptr;
    return std::make_unique<vsclab::MpiTransport>(c, v);
  };
#endif
  return vsclab::cli_main(argc, argv, options);
}
