#include "vsclab/core/saturation.h"

#include <fmt/format.h>

#include "vsclab/core/error.h"

namespace vsclab {

const ParamSchema<SaturationParams>& SaturationParams::schema() {
  static const auto s =
      ParamSchema<SaturationParams>("saturation")
          .real("lower", &SaturationParams::lower, "input unit", Range::any().with_infinite(),
                "lower bound of the applied input (-inf: none)")
          .real("upper", &SaturationParams::upper, "input unit", Range::any().with_infinite(),
                "upper bound of the applied input (inf: none); 0 for an actuator that can only "
                "pull");
  return s;
}

Saturation::Saturation(const Params& p) : p_(p) {
  Params::schema().validate(p_);
  if (!(p_.lower <= p_.upper))
    throw ParamError("saturation", "lower", fmt::format("{}", p_.lower),
                     fmt::format("must be <= upper = {}", p_.upper));
  if (p_.lower == std::numeric_limits<double>::infinity())
    throw ParamError("saturation", "lower", "inf",
                     "must be < inf (it would clamp every input to +inf)");
  if (p_.upper == -std::numeric_limits<double>::infinity())
    throw ParamError("saturation", "upper", "-inf",
                     "must be > -inf (it would clamp every input to -inf)");
}

}  // namespace vsclab
