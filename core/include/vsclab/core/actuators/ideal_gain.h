#pragma once
/// \file ideal_gain.h
/// Ideal actuator  f = K u  (no dynamics). Test 1 of the paper ("the actuator is a pure gain").

#include <array>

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
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  static constexpr bool kLanes = true;
  enum : std::size_t { kGain, kCoefficients };
  template <class T>
  using Coefficients = std::array<T, kCoefficients>;
  const Coefficients<double>& coefficients() const { return c_; }
  /// y = K u; no state.
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T*, const T* u, T* y, T*) {
    if (y) y[0] = c[kGain] * u[0];
  }

 private:
  Params p_;
  Coefficients<double> c_;
};

}  // namespace vsclab
