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

#include <vector>

#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct TransferFunctionParams {
  std::vector<double> numerator{1.0};         ///< b0 … bm, descending powers of s
  std::vector<double> denominator{1.0, 1.0};  ///< a0 … an, descending powers of s, a0 ≠ 0
  static const ParamSchema<TransferFunctionParams>& schema();
};

class TransferFunction final : public FusedBlock<TransferFunction, Filter> {
 public:
  using Params = TransferFunctionParams;
  static constexpr const char* kName = "transfer_function";
  explicit TransferFunction(const Params& p = {});
  const Params& params() const { return p_; }
  /// G(0) as the limit s → 0: ±inf when poles at the origin remain after cancelling
  /// common factors s^k, 0 when zeros do.
  double dc_gain() const;
  /// The controllable canonical realisation: y = c x + d u, ẋ_i = x_{i+1}, ẋ_{n−1} = u − Σ a x
  /// (fused_block.h: `y` or `dx` is empty when not wanted).
  void calc(double, ConstSpan x, ConstSpan u, Span y, Span dx) const {
    if (!y.empty()) y[0] = output_of(x, u[0]);
    if (!dx.empty()) derivatives_of(x, u[0], dx);
  }

 private:
  // Inline: the simulator's per-stage call (FusedBlock::do_evaluate) may be compiled in any
  // unit that emits the vtable, and should inline these wherever it is.
  double output_of(ConstSpan x, double u) const {
    double v = d_ * u;
    for (std::size_t i = 0; i < c_.size(); ++i) v += c_[i] * x[i];
    return v;
  }
  void derivatives_of(ConstSpan x, double u, Span dx) const {
    const std::size_t n = a_.size();
    if (n == 0) return;
    double last = u;
    for (std::size_t i = 0; i < n; ++i) last -= a_[n - 1 - i] * x[i];
    for (std::size_t i = 0; i + 1 < n; ++i) dx[i] = x[i + 1];
    dx[n - 1] = last;
  }
  Params p_;
  std::vector<double> a_;  ///< normalised a1..an
  std::vector<double> c_;  ///< output row
  double d_ = 0.0;
};

}  // namespace vsclab
