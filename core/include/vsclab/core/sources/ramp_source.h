#pragma once
/// \file ramp_source.h
/// A ramp that starts at t_start_s:
///
///   r(t) = initial_value + slope_per_s · max(t − t_start_s, 0),
///   ṙ = slope_per_s for t ≥ t_start_s, 0 before;   r̈ = 0.
///
/// derivative_order() is 2 with the kink left out: at t_start_s ṙ jumps (the right-hand value
/// is given) and the impulse of r̈ there is not.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_source.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct RampSourceParams {
  double initial_value = 0.0;  ///< r up to t_start_s [signal unit]
  double slope_per_s = 1.0;    ///< ṙ from t_start_s on [signal unit/s]
  double t_start_s = 0.0;      ///< time the ramp starts [s]
  static const ParamSchema<RampSourceParams>& schema();
};

struct RampSourceCoefficientNames {
  enum : std::size_t { kInitial, kSlope, kTStart, kCoefficients };
};

class RampSource final : public FusedSource<RampSource>,
                         public LaneCoefficients<RampSourceCoefficientNames> {
 public:
  using Params = RampSourceParams;
  static constexpr const char* kName = "ramp";
  explicit RampSource(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  template <class T>
  static BasicSourceValue<T> value_t(const Coefficients<T>& c, double t) {
    using Ops = lane::Ops<T>;
    const auto before = T(t) < c[kTStart];
    return {Ops::select(before, c[kInitial], c[kInitial] + c[kSlope] * (T(t) - c[kTStart])),
            Ops::select(before, T(0.0), c[kSlope]), T(0.0)};
  }

 private:
  Params p_;
};

}  // namespace vsclab
