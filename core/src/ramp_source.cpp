#include "vsclab/core/sources/ramp_source.h"

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<RampSourceParams>& RampSourceParams::schema() {
  using P = RampSourceParams;
  static const auto s =
      ParamSchema<P>(RampSource::kName)
          .real("initial_value", &P::initial_value, "signal unit", Range::any(),
                "r for t <= t_start_s")
          .real("slope_per_s", &P::slope_per_s, "signal unit/s", Range::any(),
                "dr/dt from t_start_s on")
          .real("t_start_s", &P::t_start_s, "s", Range::any(), "time the ramp starts");
  return s;
}

RampSource::Coefficients<double> RampSource::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kInitial>(p.initial_value), at<kSlope>(p.slope_per_s),
                 at<kTStart>(p.t_start_s));
}

RampSource::RampSource(const Params& p) : FusedSource(kName, 2), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_ramp_source(Catalog& c) {
  add_component<RampSource>(c.sources,
                            "ramp r = initial_value + slope_per_s * max(t - t_start_s, 0)");
}
}  // namespace builtin
}  // namespace vsclab
