#pragma once
/// \file ideal_gain.h
/// Ideal actuator  f = K u  (no dynamics). Test 1 of the paper ("the actuator is a pure gain").

#include "vsclab/core/block_kernel.h"
#include "vsclab/core/actuator.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct IdealGainParams {
  double gain = 1.0;  ///< K [force unit per command unit]
  static const ParamSchema<IdealGainParams>& schema();
};

class IdealGain final : public Actuator {
 public:
  using Params = IdealGainParams;
  static constexpr const char* kName = "ideal_gain";
  explicit IdealGain(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  VSCLAB_BLOCK_KERNEL_FRIEND(IdealGain);
  void do_derivatives(double, ConstSpan, ConstSpan, Span) const override {}
  void do_output(double, ConstSpan, ConstSpan u, Span y) const override { y[0] = p_.gain * u[0]; }
  Params p_;
};

}  // namespace vsclab
