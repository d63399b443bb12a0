#pragma once
/// \file alloc_counter.h
/// Counts heap allocations of the whole program. alloc_counter.cpp replaces the global
/// operator new/delete (every form: plain, array, nothrow, aligned) with malloc/free plus a
/// relaxed atomic counter; link it into a benchmark or test executable, never into a library.
/// The count includes allocations made by any thread and any library (Google Benchmark's
/// own bookkeeping too), so measure a difference around the code of interest, with nothing
/// else running.

#include <cstdint>
#include <string>
#include <vector>

#include "vsclab/core/signal_sink.h"

namespace vsclab::bench {

/// Calls to any global operator new since the program started.
std::uint64_t allocation_count();

/// Allocations made while `f()` runs.
template <class F>
std::uint64_t allocations_during(F&& f) {
  const std::uint64_t before = allocation_count();
  f();
  return allocation_count() - before;
}

/// A sink for a run with decimation 1 that records the allocation count at its second and at
/// its last row: what the stepping loop itself allocates, setup and finish excluded.
class AllocationProbe final : public SignalSink {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(ConstSpan) override {
    if (rows_++ == 1) first_ = allocation_count();
    last_ = allocation_count();
  }
  void end() override {}
  std::uint64_t loop_allocations() const { return rows_ > 1 ? last_ - first_ : 0; }
  std::int64_t rows() const { return static_cast<std::int64_t>(rows_); }

 private:
  std::uint64_t rows_ = 0, first_ = 0, last_ = 0;
};

}  // namespace vsclab::bench
