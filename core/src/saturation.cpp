#include "vsclab/core/saturation.h"

#include "vsclab/core/error.h"

namespace vsclab {

const ParamSchema<SaturationParams>& SaturationParams::schema() {
  static const auto s = ParamSchema<SaturationParams>("saturation")
      .real("lower", &SaturationParams::lower, "input unit", Range::any().with_infinite(),
            "lower bound of the applied input (-inf: none)")
      .real("upper", &SaturationParams::upper, "input unit", Range::any().with_infinite(),
            "upper bound of the applied input (inf: none); the pantograph's wire can only pull: 0");
  return s;
}

Saturation::Saturation(const Params& p) : p_(p) {
  Params::schema().validate(p_);
  if (!(p_.lower <= p_.upper))
    throw ParamError("saturation", "lower", std::to_string(p_.lower),
                     "must be <= upper = " + std::to_string(p_.upper));
}

}  // namespace vsclab
