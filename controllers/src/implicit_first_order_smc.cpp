#include "vsclab/controllers/implicit_first_order_smc.h"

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

ImplicitFirstOrderSmc::Coefficients<double> ImplicitFirstOrderSmc::coefficients_of(
    const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kK>(p.K), at<kG>(p.g), at<kU0>(p.u0));
}

ImplicitFirstOrderSmc::ImplicitFirstOrderSmc(const Params& p)
    : Controller(kName, 1, 1, 0, 0, ControllerInput::SlidingVariable), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void ImplicitFirstOrderSmc::do_sample(const ControllerSample& s, Span, ConstSpan, Span u) const {
  assert(s.period_s > 0.0);  // the simulator samples with a positive period
  sample_t<double>(coefficients(), {s.sigma.data(), nullptr, s.period_s}, nullptr, u.data());
}

std::unique_ptr<const LaneController> ImplicitFirstOrderSmc::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<ImplicitFirstOrderSmc>(lanes, arch);
}

namespace builtin {
void register_smc1_implicit(Catalog& c) {
  add_component<ImplicitFirstOrderSmc>(
      c.controllers,
      "first-order SMC, implicit: u = u0 - K proj[-1,1](sigma/(T g K)), g the input gain of sigma");
}
}  // namespace builtin
}  // namespace vsclab
