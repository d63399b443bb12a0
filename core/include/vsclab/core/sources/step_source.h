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

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct StepSourceParams {
  double initial_value = 0.0;  ///< r before the step [signal unit]
  double final_value = 1.0;    ///< r from the step on [signal unit]
  double t_step_s = 0.0;       ///< time of the jump [s]
  static const ParamSchema<StepSourceParams>& schema();
};

class StepSource final : public Source {
 public:
  using Params = StepSourceParams;
  static constexpr const char* kName = "step";
  explicit StepSource(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  SourceValue do_evaluate(double t) const override {
    return {t < p_.t_step_s ? p_.initial_value : p_.final_value, 0.0, 0.0};
  }
  Params p_;
};

}  // namespace vsclab
