#include "vsclab/controllers/first_order_smc.h"

#include <algorithm>

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/sign.h"

namespace vsclab {

const ParamSchema<FirstOrderSmcParams>& FirstOrderSmcParams::schema() {
  using P = FirstOrderSmcParams;
  static const auto s =
      ParamSchema<P>(FirstOrderSmc::kName)
          .real("K", &P::K, "command unit", Range::positive(), "switching gain")
          .real("phi", &P::phi, "output unit", Range::non_negative(),
                "boundary-layer width; 0: sgn")
          .real("u0", &P::u0, "command unit", Range::any(),
                "constant command offset (the pantograph's static wire force, -40 N)");
  return s;
}

FirstOrderSmc::Coefficients<double> FirstOrderSmc::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kK>(p.K), at<kPhi>(p.phi), at<kU0>(p.u0));
}

FirstOrderSmc::FirstOrderSmc(const Params& p)
    : Controller(kName, 1, 1, 0, 0, ControllerInput::SlidingVariable), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void FirstOrderSmc::do_sample(const ControllerSample& s, Span, ConstSpan, Span u) const {
  sample_t<double>(coefficients(),
                   {s.sigma.data(), s.gains.empty() ? nullptr : s.gains.data(), s.period_s},
                   nullptr, u.data());
}

std::vector<SchedulableParameter> FirstOrderSmc::schedulable_parameters() const {
  return {{"K", p_.K}};
}

std::optional<DescribingFunction> FirstOrderSmc::do_describing_function() const {
  if (p_.phi > 0.0) return saturation_describing_function(p_.K, p_.phi, p_.u0);
  return relay_describing_function(p_.K, p_.u0);
}

std::unique_ptr<const LaneController> FirstOrderSmc::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<FirstOrderSmc>(lanes, arch);
}

namespace builtin {
void register_smc1(Catalog& c) {
  add_component<FirstOrderSmc>(
      c.controllers, "first-order SMC u = u0 - K sgn(e), optional boundary layer K sat(e/phi)");
}
}  // namespace builtin
}  // namespace vsclab
