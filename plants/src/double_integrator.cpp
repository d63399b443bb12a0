#include "vsclab/plants/double_integrator.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"

namespace vsclab {

const ParamSchema<DoubleIntegratorParams>& DoubleIntegratorParams::schema() {
  using P = DoubleIntegratorParams;
  static const auto s =
      ParamSchema<P>(DoubleIntegrator::kName)
          .real("gain", &P::gain, "x2 unit/s per input unit", Range::any(),
                "input gain b of x2' = b u")
          .reals("x0", &P::x0, "x1 unit, x2 unit", Range::any(), 2, 2, "initial state [x1, x2]")
          .rule("gain != 0", {"gain"}, [](const P& p) { return p.gain != 0.0; });
  return s;
}

DoubleIntegrator::Coefficients<double> DoubleIntegrator::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kGain>(p.gain));
}

DoubleIntegrator::DoubleIntegrator(const Params& p)
    : Base(kName, kStates, kInputs, kOutputs, false), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_double_integrator(Catalog& c) {
  add_component<DoubleIntegrator>(c.plants, "double integrator x1' = x2, x2' = b u, y = (x1, x2)");
}
}  // namespace builtin
}  // namespace vsclab
