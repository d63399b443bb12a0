#pragma once
/// \file ideal_gain.h
/// Ideal actuator  f = K u  (no dynamics). Test 1 of the paper ("the actuator is a pure gain").

#include "vsclab/core/actuator.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct IdealGainParams {
  double gain = 1.0;  ///< K [output unit per command unit]
  static const ParamSchema<IdealGainParams>& schema();
};

class IdealGain final : public FusedBlock<IdealGain, Actuator> {
 public:
  using Params = IdealGainParams;
  static constexpr const char* kName = "ideal_gain";
  explicit IdealGain(const Params& p = {});
  const Params& params() const { return p_; }
  /// y = K u; no state (fused_block.h).
  void calc(double, ConstSpan, ConstSpan u, Span y, Span) const {
    if (!y.empty()) y[0] = p_.gain * u[0];
  }

 private:
  Params p_;
};

}  // namespace vsclab
