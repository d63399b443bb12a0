#pragma once
/// \file recorder.h
/// (internal) What a run records into a SignalSink: the column names, and one row of values at a
/// recorded step (simulator.h lists the columns). Columns for the disturbances and σ appear only
/// when the loop has them, so a loop without them records what it always did.

#include <string>
#include <vector>

#include "chain.h"
#include "vsclab/core/run_settings.h"

namespace vsclab::detail {

class Recorder {
 public:
  Recorder(const ClosedLoop& loop, const RunSettings& settings);
  const std::vector<std::string>& columns() const { return columns_; }
  /// The plant's aux signals recorded in each row (empty unless record_aux).
  std::size_t num_aux() const { return num_aux_; }
  /// The row of time t from the stacked state x and the signals of `w` into w.row.
  void fill_row(double t, const double* x, Workspace& w) const;

 private:
  const ClosedLoop* loop_;
  bool states_;        ///< continuous states and the controller memory
  bool d_in_, d_out_;  ///< the disturbances, when the loop has them
  bool sigma_;         ///< the sliding variable, when the slot has an explicit surface
  std::size_t num_aux_ = 0;
  int n_total_ = 0;
  std::vector<std::string> columns_;
};

}  // namespace vsclab::detail
