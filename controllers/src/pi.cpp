#include "vsclab/controllers/pi.h"

#include <fmt/format.h>

#include <algorithm>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<PiParams>& PiParams::schema() {
  using P = PiParams;
  static const auto s =
      ParamSchema<P>(Pi::kName)
          .real("kp", &P::kp, "command unit / output unit", Range::any(), "proportional gain")
          .real("ki", &P::ki, "command unit / (output unit s)", Range::any(), "integral gain")
          .real("u0", &P::u0, "command unit", Range::any(), "constant command offset")
          .real("u_min", &P::u_min, "command unit", Range::any().with_infinite(),
                "lower command limit (-inf: none)")
          .real("u_max", &P::u_max, "command unit", Range::any().with_infinite(),
                "upper command limit (inf: none)")
          .choice("anti_windup", &P::anti_windup, {"clamping", "none"},
                  "conditional integration while saturated")
          .rule("u_min < u_max", {"u_min", "u_max"}, [](const P& p) { return p.u_min < p.u_max; });
  return s;
}

Pi::Pi(const Params& p) : Controller(kName, 1, 1, 1, 0), p_(p) {
  Params::schema().validate(p_);
  clamping_ = p_.anti_windup == "clamping";
}

void Pi::do_reset(const ControllerSample&, Span m, Span) const { m[0] = 0.0; }

void Pi::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  // kp and ki: the law's own, or their scheduled values now (schedulable_parameters()).
  const double kp = s.gains.empty() ? p_.kp : s.gains[0];
  const double ki = s.gains.empty() ? p_.ki : s.gains[1];
  const double err = s.reference[0] - s.measured[0];
  const double raw = p_.u0 + kp * err + m[0];
  const double out = std::clamp(raw, p_.u_min, p_.u_max);
  const bool pushing_further =
      (raw > p_.u_max && ki * err > 0.0) || (raw < p_.u_min && ki * err < 0.0);
  if (!(clamping_ && pushing_further)) m[0] += ki * s.period_s * err;
  u[0] = out;
}

std::vector<SchedulableParameter> Pi::schedulable_parameters() const {
  return {{"kp", p_.kp}, {"ki", p_.ki}};
}

namespace builtin {
void register_pi(Catalog& c) {
  add_component<Pi>(c.controllers, "PI on the error r - y with clamping anti-windup");
}
}  // namespace builtin
}  // namespace vsclab
