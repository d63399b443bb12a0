#pragma once
/// \file span.h
/// Signal views used on the per-step path: plain contiguous spans of doubles, no ownership,
/// no allocation. Blocks that want Eigen can wrap them with Eigen::Map.

#include <span>

namespace vsclab {
using ConstSpan = std::span<const double>;
using Span = std::span<double>;
}  // namespace vsclab
