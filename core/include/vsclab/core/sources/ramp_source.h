#pragma once
/// \file ramp_source.h
/// A ramp that starts at t_start_s:
///
///   r(t) = initial_value + slope_per_s · max(t − t_start_s, 0),
///   ṙ = slope_per_s for t ≥ t_start_s, 0 before;   r̈ = 0.
///
/// derivative_order() is 2 with the kink left out: at t_start_s ṙ jumps (the right-hand value
/// is given) and the impulse of r̈ there is not.

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct RampSourceParams {
  double initial_value = 0.0;  ///< r up to t_start_s [signal unit]
  double slope_per_s = 1.0;    ///< ṙ from t_start_s on [signal unit/s]
  double t_start_s = 0.0;      ///< time the ramp starts [s]
  static const ParamSchema<RampSourceParams>& schema();
};

class RampSource final : public Source {
 public:
  using Params = RampSourceParams;
  static constexpr const char* kName = "ramp";
  explicit RampSource(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  SourceValue do_evaluate(double t) const override {
    if (t < p_.t_start_s) return {p_.initial_value, 0.0, 0.0};
    return {p_.initial_value + p_.slope_per_s * (t - p_.t_start_s), p_.slope_per_s, 0.0};
  }
  Params p_;
};

}  // namespace vsclab
