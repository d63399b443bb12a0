#pragma once
/// \file alloc_counter.h
/// Counts heap allocations of the whole program. alloc_counter.cpp replaces the global
/// operator new/delete (every form: plain, array, nothrow, aligned) with malloc/free plus a
/// relaxed atomic counter; link it into a benchmark or test executable, never into a library.
/// The count includes allocations made by any thread and any library (Google Benchmark's
/// own bookkeeping too), so measure a difference around the code of interest, with nothing
/// else running.

#include <cstdint>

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

}  // namespace vsclab::bench
