#pragma once
/// \file saturation.h
/// Saturation between the actuator and the plant: u_applied = min(max(u, lower), upper),
/// the same bounds on every channel. Stateless. An actuator that can only pull has upper = 0.

#include <algorithm>
#include <limits>

#include "vsclab/core/params.h"
#include "vsclab/core/span.h"

namespace vsclab {

struct SaturationParams {
  double lower = -std::numeric_limits<double>::infinity();  ///< [input unit]
  double upper = std::numeric_limits<double>::infinity();   ///< [input unit]
  static const ParamSchema<SaturationParams>& schema();
};

class Saturation {
 public:
  using Params = SaturationParams;
  explicit Saturation(const Params& p = {});
  const Params& params() const { return p_; }
  double lower() const { return p_.lower; }
  double upper() const { return p_.upper; }
  void apply(ConstSpan in, Span out) const {
    for (std::size_t i = 0; i < in.size(); ++i) out[i] = std::clamp(in[i], p_.lower, p_.upper);
  }
  bool active(double v) const { return v < p_.lower || v > p_.upper; }

 private:
  Params p_;
};

}  // namespace vsclab
