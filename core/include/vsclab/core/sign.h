#pragma once
/// \file sign.h
/// The sign function of sliding-mode laws.

namespace vsclab {

/// sgn(v) = 1 for v > 0, −1 for v < 0, and 0 for v = 0 (the value on the sliding surface, as in
/// the set-valued sign's single-valued selection at 0) and for NaN.
constexpr double sgn(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

}  // namespace vsclab
