#pragma once
/// \file libm_sincos_table.h
/// (internal) libm's table of sin and cos at i/128 (the lanes' cos, lane_cos.h).

#include <cstddef>

#include "vsclab/core/lanes.h"

namespace vsclab::detail {

/// libm's table of sin and cos at i/128, i = 0 … 109, each as a double and a correction (440
/// doubles: sin, its correction, cos, its correction), read from the loaded libm when it is
/// glibc's on an x86-64 CPU with AVX2 and FMA (whose cos is glibc's FMA variant); nullptr
/// otherwise, or when the environment variable VSCLAB_LANE_COS=std asks for std::cos lane by
/// lane (libm_sincos_table.cpp). Found once; thread-safe.
const double* libm_sincos_table();

/// y[i] = std::cos(x[i]) for n values through the lanes' cos of `Arch` (lane::libm_cos in
/// lane_batch.h), and true; false, with y untouched, where it is not verified. For tests and
/// benchmarks; instantiated for LaneArch::Avx2 and LaneArch::Avx512 (lane_cos_avx2.cpp,
/// lane_cos_avx512.cpp).
template <LaneArch Arch>
bool lane_cos_values(const double* x, double* y, std::size_t n);
/// The same for std::sin (lane::libm_sin).
template <LaneArch Arch>
bool lane_sin_values(const double* x, double* y, std::size_t n);

}  // namespace vsclab::detail
