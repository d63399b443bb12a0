#include "vsclab/core/filters/integrator.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"

namespace vsclab {

const ParamSchema<IntegratorParams>& IntegratorParams::schema() {
  static const auto s =
      ParamSchema<IntegratorParams>(Integrator::kName)
          .real("gain", &IntegratorParams::gain, "1/s", Range::any(), "integrator gain K in K/s")
          .real("initial_output", &IntegratorParams::initial_output, "output unit", Range::any(),
                "output at t0");
  return s;
}

Integrator::Coefficients<double> Integrator::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kGain>(p.gain));
}

Integrator::Integrator(const Params& p) : Base(kName, 1, 1, 1, false), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_integrator(Catalog& c) {
  add_component<Integrator>(c.filters, "integrator K/s (chattering avoidance)");
}
}  // namespace builtin
}  // namespace vsclab
