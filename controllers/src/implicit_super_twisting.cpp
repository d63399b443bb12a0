#include "vsclab/controllers/implicit_super_twisting.h"

#include <cassert>
#include <cmath>

#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/sign.h"

namespace vsclab {

const ParamSchema<ImplicitSuperTwistingParams>& ImplicitSuperTwistingParams::schema() {
  using P = ImplicitSuperTwistingParams;
  static const auto s =
      with_super_twisting_gains(ParamSchema<P>(ImplicitSuperTwisting::kName))
          .real("g", &P::g, "sigma unit/(s command unit)", Range::positive(),
                "nominal input gain of sigma (sigma' = g u + d): 1 for the double integrator, "
                "C B1 = b1/m2 for the pantograph")
          .real("u0", &P::u0, "command unit", Range::any(), "constant command offset");
  return s;
}

ImplicitSuperTwisting::Coefficients<double> ImplicitSuperTwisting::coefficients_of(
    const Params& p) {
  Params::schema().validate(p);
  const SuperTwistingGains gains = super_twisting_gains(p.C, p.lambda, p.alpha);
  return by_name(at<kLambda>(gains.lambda), at<kAlpha>(gains.alpha), at<kG>(p.g), at<kU0>(p.u0));
}

ImplicitSuperTwisting::ImplicitSuperTwisting(const Params& p)
    : Controller(kName, 1, 1, 1, 0, ControllerInput::SlidingVariable), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void ImplicitSuperTwisting::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  assert(s.period_s > 0.0);  // the simulator samples with a positive period
  sample_t<double>(coefficients(), {s.sigma.data(), nullptr, s.period_s}, m.data(), u.data());
}

std::unique_ptr<const LaneController> ImplicitSuperTwisting::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<ImplicitSuperTwisting>(lanes, arch);
}

namespace builtin {
void register_super_twisting_implicit(Catalog& c) {
  add_component<ImplicitSuperTwisting>(
      c.controllers,
      "super-twisting, implicit: the backward-Euler step solved exactly (Brogliato et al.)");
}
}  // namespace builtin
}  // namespace vsclab
