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

#include "vsclab/core/block_kernel.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct TransferFunctionParams {
  std::vector<double> numerator{1.0};         ///< b0 … bm, descending powers of s
  std::vector<double> denominator{1.0, 1.0};  ///< a0 … an, descending powers of s, a0 ≠ 0
  static const ParamSchema<TransferFunctionParams>& schema();
};

class TransferFunction final : public Filter {
 public:
  using Params = TransferFunctionParams;
  static constexpr const char* kName = "transfer_function";
  explicit TransferFunction(const Params& p = {});
  const Params& params() const { return p_; }
  /// G(0) as the limit s → 0: ±inf when poles at the origin remain after cancelling
  /// common factors s^k, 0 when zeros do.
  double dc_gain() const;

 private:
  VSCLAB_BLOCK_KERNEL_FRIEND(TransferFunction);
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override;
  void do_output(double, ConstSpan x, ConstSpan u, Span y) const override;
  Params p_;
  std::vector<double> a_;  ///< normalised a1..an
  std::vector<double> c_;  ///< output row
  double d_ = 0.0;
};

}  // namespace vsclab
