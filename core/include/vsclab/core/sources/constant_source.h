#pragma once
/// \file constant_source.h
/// r(t) = value, ṙ = r̈ = 0.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_source.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct ConstantSourceParams {
  double value = 0.0;  ///< [signal unit]
  static const ParamSchema<ConstantSourceParams>& schema();
};

struct ConstantSourceCoefficientNames {
  enum : std::size_t { kValue, kCoefficients };
};

class ConstantSource final : public FusedSource<ConstantSource>,
                             public LaneCoefficients<ConstantSourceCoefficientNames> {
 public:
  using Params = ConstantSourceParams;
  static constexpr const char* kName = "constant";
  explicit ConstantSource(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  template <class T>
  static BasicSourceValue<T> value_t(const Coefficients<T>& c, double) {
    return {c[kValue], T(0.0), T(0.0)};
  }

 private:
  Params p_;
};

}  // namespace vsclab
