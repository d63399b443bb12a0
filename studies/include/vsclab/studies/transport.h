#pragma once
/// \file transport.h
/// How the runs of a study are shared among processes and their results brought together.
/// run_study gives process `rank` of `size` every size-th run still to do (round robin over the
/// runs in study order) and gathers every process's records on rank 0, which alone writes the
/// summary, the tables, the report and the figures. `vsclab tune` and `vsclab falsify` share
/// each batch the same way and also broadcast the gathered records, so that every process's
/// optimiser takes the same decisions (search_command.h). A single process is rank 0 of 1
/// (SingleProcess); the `vsclab` program provides an MPI implementation when built with MPI.
/// The library itself does not depend on MPI.

#include <string>
#include <vector>

namespace vsclab {

class CaseTransport {
 public:
  virtual ~CaseTransport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Returns when every process has called it.
  virtual void barrier() = 0;
  /// Every process passes a text; rank 0 receives all of them in rank order, the others nothing.
  virtual std::vector<std::string> gather(const std::string& mine) = 0;
  /// Rank 0's `text` on every process (the others' argument is ignored).
  virtual std::string broadcast(const std::string& text) = 0;
  /// The logical or of `v` over all processes, on every process.
  virtual bool any(bool v) = 0;
  /// Processes of the job on this node, which share its hardware threads (1 if unknown).
  virtual int local_size() const { return 1; }
  /// After an error on this process, which the others would wait for at their next barrier:
  /// ends every process of the job with exit code `code`. One process (the default) has no
  /// one waiting: it returns, and the caller reports the error as usual.
  virtual void abort_job(int code) { (void)code; }
};

/// One process: rank 0 of 1.
class SingleProcess final : public CaseTransport {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void barrier() override {}
  std::vector<std::string> gather(const std::string& mine) override { return {mine}; }
  std::string broadcast(const std::string& text) override { return text; }
  bool any(bool v) override { return v; }
};

}  // namespace vsclab
