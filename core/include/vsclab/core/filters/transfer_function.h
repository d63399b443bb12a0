#pragma once
/// \file transfer_function.h
/// A proper SISO transfer function from its coefficients in descending powers of s:
///
///   G(s) = (b0 sⁿ + b1 sⁿ⁻¹ + … + bn) / (a0 sⁿ + a1 sⁿ⁻¹ + … + an),   a0 ≠ 0,
///
/// realised in controllable canonical form after normalising a0 = 1:
///   ẋ_i = x_{i+1} (i < n),   ẋ_n = u − Σ_{i=1..n} a_{n+1−i} x_i,
///   y = Σ_{i=1..n} (b_{n+1−i} − a_{n+1−i} b0) x_i + b0 u.
/// A numerator shorter than the denominator is padded with leading zeros; a longer one
/// (improper) is refused. Zero initial state. Direct feedthrough when b0 ≠ 0.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct TransferFunctionParams {
  std::vector<double> numerator{1.0};         ///< b0 … bm, descending powers of s
  std::vector<double> denominator{1.0, 1.0};  ///< a0 … an, descending powers of s, a0 ≠ 0
  static const ParamSchema<TransferFunctionParams>& schema();
};

/// The realisation's coefficients (LaneCoefficientVector, coefficients.h), for order n:
/// [b0, a1 … an, c_0 … c_{n−1}] with a and b normalised by a0 and y = Σ c_i x_i + b0 u.
class TransferFunction final : public FusedBlock<TransferFunction, Filter>,
                               public LaneCoefficientVector {
 public:
  using Params = TransferFunctionParams;
  static constexpr const char* kName = "transfer_function";
  /// The largest order with a lane path (the lanes' evaluation holds at most 16 states); a
  /// higher one runs in the scalar path.
  static constexpr int kMaxLaneOrder = 16;
  explicit TransferFunction(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run: zero.
  static void initial_state_of(const Params&, Span x0) { std::fill(x0.begin(), x0.end(), 0.0); }
  const Params& params() const { return p_; }
  /// G(0) as the limit s → 0: ±inf when poles at the origin remain after cancelling
  /// common factors s^k, 0 when zeros do.
  double dc_gain() const;
  // The lane path (fused_block.h): one evaluation for one case, for W lanes and on dual numbers.
  /// The controllable canonical realisation: y = c x + b0 u, ẋ_i = x_{i+1}, ẋ_{n−1} = u − Σ a x
  /// (`y` or `dx` null when not wanted).
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    const std::size_t n = (c.size() - 1) / 2;
    // On the lanes (lanes_compatible), the order is at most kMaxLaneOrder.
    if constexpr (requires { T::size; })  // a SIMD batch
      if (n > static_cast<std::size_t>(kMaxLaneOrder)) __builtin_unreachable();
    if (y) {
      T v = c[0] * u[0];
      for (std::size_t i = 0; i < n; ++i) v = v + c[1 + n + i] * x[i];
      y[0] = v;
    }
    if (!dx || n == 0) return;
    T last = u[0];
    for (std::size_t i = 0; i < n; ++i) last = last - c[n - i] * x[i];  // a_{n−i} x_i
    for (std::size_t i = 0; i + 1 < n; ++i) dx[i] = x[i + 1];
    dx[n - 1] = last;
  }
  /// Lanes share a pass when their orders are equal and have a lane path.
  bool lanes_compatible(const TransferFunction& other) const {
    return num_states() <= kMaxLaneOrder && other.num_states() == num_states();
  }

 private:
  Params p_;
};

}  // namespace vsclab
