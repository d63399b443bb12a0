#pragma once
/// \file table_sink.h
/// A signal sink that keeps every recorded row of a run in memory (the Python module's
/// results, whose signals become NumPy arrays), passing the rows on to the run's CSV file.

#include <cstddef>
#include <string>
#include <vector>

#include "vsclab/core/signal_sink.h"

namespace vsclab::python {

/// The rows of one run: column names and the values row by row (rows × columns.size()).
struct SignalTable {
  std::vector<std::string> columns;
  std::vector<double> values;
  bool complete = false;  ///< end() was called: the run finished (ok or failed), not interrupted
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
};

/// Appends each row to `into` and passes it on to `next` (nullptr: none).
class TableSink final : public SignalSink {
 public:
  TableSink(SignalSink* next, SignalTable& into) : next_(next), into_(into) {}
  void begin(const std::vector<std::string>& columns) override {
    into_.columns = columns;
    into_.values.clear();
    if (next_) next_->begin(columns);
  }
  void row(ConstSpan v) override {
    into_.values.insert(into_.values.end(), v.begin(), v.end());
    if (next_) next_->row(v);
  }
  void end() override {
    into_.complete = true;
    if (next_) next_->end();
  }
  void abort() override {
    into_.values.clear();
    if (next_) next_->abort();
  }

 private:
  SignalSink* next_;
  SignalTable& into_;
};

}  // namespace vsclab::python
