#include "vsclab/core/sources/step_source.h"

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<StepSourceParams>& StepSourceParams::schema() {
  using P = StepSourceParams;
  static const auto s =
      ParamSchema<P>(StepSource::kName)
          .real("initial_value", &P::initial_value, "signal unit", Range::any(),
                "r for t < t_step_s")
          .real("final_value", &P::final_value, "signal unit", Range::any(), "r for t >= t_step_s")
          .real("t_step_s", &P::t_step_s, "s", Range::any(), "time of the jump");
  return s;
}

StepSource::Coefficients<double> StepSource::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kInitial>(p.initial_value), at<kFinal>(p.final_value), at<kTStep>(p.t_step_s));
}

StepSource::StepSource(const Params& p) : FusedSource(kName, 2), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_step_source(Catalog& c) {
  add_component<StepSource>(c.sources,
                            "step from initial_value to final_value at t_step_s (dr/dt = 0 a.e.)");
}
}  // namespace builtin
}  // namespace vsclab
