#pragma once
/// \file ideal_gain.h
/// Ideal actuator  f = K u  (no dynamics). Test 1 of the paper ("the actuator is a pure gain").

#include <algorithm>

#include "vsclab/core/actuator.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct IdealGainParams {
  double gain = 1.0;  ///< K [output unit per command unit]
  static const ParamSchema<IdealGainParams>& schema();
};

/// The names of IdealGain's coefficients (coefficients.h), the class's own through its base.
struct IdealGainCoefficientNames {
  enum : std::size_t { kGain, kCoefficients };
};

class IdealGain final : public FusedBlock<IdealGain, Actuator>,
                        public LaneCoefficients<IdealGainCoefficientNames> {
 public:
  using Params = IdealGainParams;
  static constexpr const char* kName = "ideal_gain";
  explicit IdealGain(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run: zero.
  static void initial_state_of(const Params&, Span x0) { std::fill(x0.begin(), x0.end(), 0.0); }
  const Params& params() const { return p_; }
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// y = K u; no state.
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T*, const T* u, T* y, T*) {
    if (y) y[0] = c[kGain] * u[0];
  }

 private:
  Params p_;
};

}  // namespace vsclab
