#pragma once
/// \file capture_sink.h
/// A signal sink that keeps (t, value) of some signals in memory (private to vsclab_studies):
/// the runs a convergence table compares with a reference run record the compared signal
/// this way, and the runs of a time figure the signals it low-passes, whether or not they also
/// write a CSV file.

#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "vsclab/core/signal_sink.h"

namespace vsclab {

/// Passes rows on to `next` (the CSV file; nullptr for a run without signals) and appends
/// (t, value) of each of `signals` to `into[signal]`.
class CaptureSink final : public SignalSink {
 public:
  using Series = std::map<std::string, std::vector<std::pair<double, double>>>;
  CaptureSink(SignalSink* next, const std::set<std::string>& signals, Series& into)
      : next_(next), signals_(signals), into_(into) {}
  void begin(const std::vector<std::string>& columns) override {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (signals_.count(columns[i])) cols_.emplace_back(i, &into_[columns[i]]);
    if (next_) next_->begin(columns);
  }
  void row(ConstSpan v) override {
    for (auto& [i, series] : cols_) series->emplace_back(v[0], v[i]);
    if (next_) next_->row(v);
  }
  void end() override {
    if (next_) next_->end();
  }
  void abort() override {
    if (next_) next_->abort();
  }

 private:
  SignalSink* next_;
  const std::set<std::string>& signals_;
  Series& into_;
  std::vector<std::pair<std::size_t, std::vector<std::pair<double, double>>*>> cols_;
};

}  // namespace vsclab
