#include "vsclab/controllers/implicit_first_order_smc.h"

#include <algorithm>
#include <cassert>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<ImplicitFirstOrderSmcParams>& ImplicitFirstOrderSmcParams::schema() {
  using P = ImplicitFirstOrderSmcParams;
  static const auto s =
      ParamSchema<P>(ImplicitFirstOrderSmc::kName)
          .real("K", &P::K, "command unit", Range::positive(), "switching gain")
          .real("g", &P::g, "sigma unit/(s command unit)", Range::positive(),
                "nominal input gain of sigma (sigma' = g u + d): 1 for the double integrator, "
                "C B1 = b1/m2 for the pantograph")
          .real("u0", &P::u0, "command unit", Range::any(),
                "constant command offset (the pantograph's static wire force, -40 N)");
  return s;
}

ImplicitFirstOrderSmc::ImplicitFirstOrderSmc(const Params& p)
    : Controller(kName, 1, 1, 0, 0, ControllerInput::SlidingVariable), p_(p) {
  Params::schema().validate(p_);
}

void ImplicitFirstOrderSmc::do_sample(const ControllerSample& s, Span, ConstSpan, Span u) const {
  assert(s.period_s > 0.0);                       // the simulator samples with a positive period
  const double width = s.period_s * p_.g * p_.K;  // T g K: the linear zone of σ_k
  u[0] = p_.u0 - p_.K * std::clamp(s.sigma[0] / width, -1.0, 1.0);
}

namespace builtin {
void register_smc1_implicit(Catalog& c) {
  add_component<ImplicitFirstOrderSmc>(
      c.controllers,
      "first-order SMC, implicit: u = u0 - K proj[-1,1](sigma/(T g K)), g the input gain of sigma");
}
}  // namespace builtin
}  // namespace vsclab
