#pragma once
/// \file signal_sink.h
/// Where the simulator streams recorded signals: one row per recorded sample, so long runs do
/// not hold signals in memory. csv_writer.h is the file implementation.

#include <string>
#include <vector>

#include "vsclab/core/span.h"

namespace vsclab {

class SignalSink {
 public:
  virtual ~SignalSink();
  virtual void begin(const std::vector<std::string>& columns) = 0;
  virtual void row(ConstSpan values) = 0;
  /// Called once after the last row (also after a failed run, with what was recorded).
  virtual void end() = 0;
  /// Called instead of end() when the run was interrupted: what was written is not a result.
  virtual void abort() {}
};

}  // namespace vsclab
