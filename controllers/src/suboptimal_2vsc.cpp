#include "vsclab/controllers/suboptimal_2vsc.h"

#include <cmath>

#include "vsclab/core/catalog.h"
#include "vsclab/core/sign.h"

namespace vsclab {
const ParamSchema<Suboptimal2VscParams>& Suboptimal2VscParams::schema() {
  using P = Suboptimal2VscParams;
  static const auto s =
      ParamSchema<P>(Suboptimal2Vsc::kName)
          .real("V", &P::V, "command unit", Range::positive(), "control magnitude V of eq. (16)")
          .real("beta", &P::beta, "", Range::open(0.5, 1.0),
                "anticipation factor beta of eq. (16)");
  return s;
}

Suboptimal2Vsc::Coefficients<double> Suboptimal2Vsc::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kV>(p.V), at<kBeta>(p.beta));
}

Suboptimal2Vsc::Suboptimal2Vsc(const Params& p)
    : Controller(kName, 1, 1, 3, 0, ControllerInput::SlidingVariable), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void Suboptimal2Vsc::do_reset(const ControllerSample& first, Span m, Span) const {
  const double e0 = first.sigma[0];
  m[0] = e0;   // e_prev
  m[1] = e0;   // e_M starts at e(0)
  m[2] = 0.0;  // no difference seen yet
}

void Suboptimal2Vsc::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  sample_t<double>(coefficients(),
                   {s.sigma.data(), s.gains.empty() ? nullptr : s.gains.data(), s.period_s},
                   m.data(), u.data());
}

std::vector<SchedulableParameter> Suboptimal2Vsc::schedulable_parameters() const {
  return {{"V", p_.V}, {"beta", p_.beta}};
}

std::optional<DescribingFunction> Suboptimal2Vsc::do_describing_function() const {
  DescribingFunction df = phase_lead_relay_describing_function(p_.V, std::asin(p_.beta));
  df.name = "sub-optimal 2-VSC: relay with phase lead asin(beta)";
  return df;
}

std::unique_ptr<const LaneController> Suboptimal2Vsc::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<Suboptimal2Vsc>(lanes, arch);
}

namespace builtin {
void register_vsc2(Catalog& c) {
  add_component<Suboptimal2Vsc>(c.controllers,
                                "generalized sub-optimal 2-VSC v = -V sgn(e - beta e_M), eq. (16)");
}
}  // namespace builtin
}  // namespace vsclab
