#pragma once
/// \file lane_allocator.h
/// (internal) The allocator of the ensemble engine's lane arrays (ensemble_engine.h). Included
/// only by the per-architecture units, after lane_batch.h.

#include <xsimd/xsimd.hpp>

namespace vsclab::detail {

/// xsimd's 64-byte aligned allocator, as a type of its own for each Batch. The lane units are
/// compiled per instruction set, and the linker keeps one copy of an inline function for all
/// its callers: with one allocator type for both, the AVX2 engine could call the vector
/// functions of the AVX-512 unit (tests/tools/check_lane_isa.sh checks that no function without
/// its instruction set in its name has AVX instructions).
template <class T, class Batch>
struct LaneAllocator : xsimd::aligned_allocator<T, 64> {
  template <class U>
  struct rebind {
    using other = LaneAllocator<U, Batch>;
  };
  LaneAllocator() noexcept = default;
  template <class U>
  LaneAllocator(const LaneAllocator<U, Batch>&) noexcept {}  // NOLINT: an allocator converts
};

}  // namespace vsclab::detail
