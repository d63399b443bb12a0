#pragma once
/// \file step_source.h
/// A step at t_step_s:
///
///   r(t) = initial_value   for t < t_step_s,
///   r(t) = final_value     for t ≥ t_step_s   (right-continuous: the jump belongs to t_step_s),
///   ṙ = r̈ = 0 almost everywhere.
///
/// derivative_order() is 2 with the jump left out: ṙ and r̈ are 0 on both pieces, and the Dirac
/// impulse of ṙ at t_step_s is not given (a tracking surface sees the jump through r only).

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_source.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct StepSourceParams {
  double initial_value = 0.0;  ///< r before the step [signal unit]
  double final_value = 1.0;    ///< r from the step on [signal unit]
  double t_step_s = 0.0;       ///< time of the jump [s]
  static const ParamSchema<StepSourceParams>& schema();
};

struct StepSourceCoefficientNames {
  enum : std::size_t { kInitial, kFinal, kTStep, kCoefficients };
};

class StepSource final : public FusedSource<StepSource>,
                         public LaneCoefficients<StepSourceCoefficientNames> {
 public:
  using Params = StepSourceParams;
  static constexpr const char* kName = "step";
  explicit StepSource(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  template <class T>
  static BasicSourceValue<T> value_t(const Coefficients<T>& c, double t) {
    return {lane::Ops<T>::select(T(t) < c[kTStep], c[kInitial], c[kFinal]), T(0.0), T(0.0)};
  }

 private:
  Params p_;
};

}  // namespace vsclab
