#pragma once
/// \file dual.h
/// Dual numbers v + d·ε (ε² = 0) for forward-mode automatic differentiation of a block's
/// evaluation `calc_t<T>` (fused_block.h): evaluated on Duals whose `d` seeds one direction (a
/// unit vector of the state, of the input or of a coefficient), calc_t gives the value and, in
/// `d`, the exact directional derivative — one column of the block's Jacobians, with no step
/// size and no truncation error. The value part takes the operations of the double evaluation
/// in the same order, so it equals that evaluation to the bit.
///
/// A discontinuity written as lane::Ops<T>::select (a comparison of values) differentiates the
/// branch taken. Elementary functions come through lane::Ops (cos, sin, sqrt) with their
/// derivatives; lane::Ops<T>::map(x, f), a function the library cannot differentiate, does not
/// compile on Duals: a block that needs it declares `kJacobian = false` (its Jacobians are then
/// central differences).

#include <cmath>

#include "vsclab/core/lanes.h"

namespace vsclab {

/// A comparison of Duals' values: a mask, as a comparison of SIMD batches gives one, combined with
/// & and | and read by lane::Ops<Dual>::select (a plain bool & bool of two comparisons would be
/// a bitwise operation on calls, which Clang warns of).
struct DualMask {
  bool value = false;
  friend constexpr DualMask operator&(DualMask a, DualMask b) { return {a.value && b.value}; }
  friend constexpr DualMask operator|(DualMask a, DualMask b) { return {a.value || b.value}; }
  friend constexpr DualMask operator!(DualMask a) { return {!a.value}; }
  constexpr explicit operator bool() const { return value; }
};

struct Dual {
  double v = 0.0;  ///< value
  double d = 0.0;  ///< derivative along the seeded direction
  constexpr Dual() = default;
  /// A constant (derivative 0): lets calc_t write `2.0 * x` and `T(0.0)`.
  constexpr Dual(double value) : v(value) {}  // NOLINT(google-explicit-constructor)
  constexpr Dual(double value, double derivative) : v(value), d(derivative) {}

  friend constexpr Dual operator-(Dual a) { return {-a.v, -a.d}; }
  friend constexpr Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
  friend constexpr Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
  friend constexpr Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
  friend constexpr Dual operator/(Dual a, Dual b) {
    return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)};
  }
  constexpr Dual& operator+=(Dual b) { return *this = *this + b; }
  constexpr Dual& operator-=(Dual b) { return *this = *this - b; }
  constexpr Dual& operator*=(Dual b) { return *this = *this * b; }
  constexpr Dual& operator/=(Dual b) { return *this = *this / b; }
  // Comparisons are of values: they choose a branch, as they do on double.
  friend constexpr DualMask operator==(Dual a, Dual b) { return {a.v == b.v}; }
  friend constexpr DualMask operator!=(Dual a, Dual b) { return {a.v != b.v}; }
  friend constexpr DualMask operator<(Dual a, Dual b) { return {a.v < b.v}; }
  friend constexpr DualMask operator<=(Dual a, Dual b) { return {a.v <= b.v}; }
  friend constexpr DualMask operator>(Dual a, Dual b) { return {a.v > b.v}; }
  friend constexpr DualMask operator>=(Dual a, Dual b) { return {a.v >= b.v}; }
};

namespace lane {

template <>
struct Ops<Dual> {
  static Dual select(DualMask m, Dual a, Dual b) { return m.value ? a : b; }
  static Dual cos(Dual x) { return {std::cos(x.v), -std::sin(x.v) * x.d}; }
  static Dual sin(Dual x) { return {std::sin(x.v), std::cos(x.v) * x.d}; }
  static Dual neg(Dual x) { return -x; }
  static Dual sqrt(Dual x) {
    const double r = std::sqrt(x.v);
    return {r, x.d / (2.0 * r)};
  }
  template <class F>
  static Dual map(Dual, F&&) {
    static_assert(sizeof(F) == 0,
                  "lane::Ops<T>::map has no derivative: use Ops::cos/sin/sqrt, or declare "
                  "`static constexpr bool kJacobian = false;` in the block (fused_block.h)");
    return {};
  }
};

}  // namespace lane
}  // namespace vsclab
