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

Suboptimal2Vsc::Suboptimal2Vsc(const Params& p)
    : Controller(kName, 1, 1, 3, 0, ControllerInput::SlidingVariable), p_(p) {
  Params::schema().validate(p_);
}

void Suboptimal2Vsc::do_reset(const ControllerSample& first, Span m, Span) const {
  const double e0 = first.sigma[0];
  m[0] = e0;   // e_prev
  m[1] = e0;   // e_M starts at e(0)
  m[2] = 0.0;  // no difference seen yet
}

void Suboptimal2Vsc::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  const double e = s.sigma[0];
  const double d = sgn(e - m[0]);
  if (d != 0.0) {
    if (m[2] != 0.0 && d != m[2]) m[1] = m[0];  // e_{k-1} was an extremum
    m[2] = d;
  }
  m[0] = e;
  // V and beta: the law's own, or their scheduled values now (schedulable_parameters()).
  const double V = s.gains.empty() ? p_.V : s.gains[0];
  const double beta = s.gains.empty() ? p_.beta : s.gains[1];
  u[0] = -V * sgn(e - beta * m[1]);  // eq. (16)
}

std::vector<SchedulableParameter> Suboptimal2Vsc::schedulable_parameters() const {
  return {{"V", p_.V}, {"beta", p_.beta}};
}

std::optional<DescribingFunction> Suboptimal2Vsc::do_describing_function() const {
  DescribingFunction df = phase_lead_relay_describing_function(p_.V, std::asin(p_.beta));
  df.name = "sub-optimal 2-VSC: relay with phase lead asin(beta)";
  return df;
}

namespace builtin {
void register_vsc2(Catalog& c) {
  add_component<Suboptimal2Vsc>(c.controllers,
                                "generalized sub-optimal 2-VSC v = -V sgn(e - beta e_M), eq. (16)");
}
}  // namespace builtin
}  // namespace vsclab
