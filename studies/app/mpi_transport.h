#pragma once
/// \file mpi_transport.h
/// CaseTransport over MPI (MPI_COMM_WORLD), for `mpirun -np N vsclab sweep study.toml` (and `tune`,
/// `falsify`). Built only with VSCLAB_WITH_MPI. Construction calls MPI_Init, destruction
/// MPI_Finalize.

#include <string>
#include <vector>

#include "vsclab/studies/transport.h"

namespace vsclab {

/// True if this process was started by an MPI launcher (mpirun/mpiexec of Open MPI, or a
/// PMI/PMIx launcher such as srun): only then does `vsclab` initialise MPI.
bool launched_by_mpi();

class MpiTransport final : public CaseTransport {
 public:
  MpiTransport(int* argc, char*** argv);
  ~MpiTransport() override;
  MpiTransport(const MpiTransport&) = delete;
  MpiTransport& operator=(const MpiTransport&) = delete;
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void barrier() override;
  std::vector<std::string> gather(const std::string& mine) override;
  std::string broadcast(const std::string& text) override;
  bool any(bool v) override;
  /// Processes of the job on this node (OMPI_COMM_WORLD_LOCAL_SIZE), 1 if unknown.
  int local_size() const override;
  /// MPI_Abort: ends every process of the job.
  [[noreturn]] void abort_job(int code) override;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace vsclab
