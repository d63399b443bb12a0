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

Pi::Coefficients<double> Pi::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kKp>(p.kp), at<kKi>(p.ki), at<kU0>(p.u0), at<kUmin>(p.u_min),
                 at<kUmax>(p.u_max), at<kClamping>(p.anti_windup == "clamping" ? 1.0 : 0.0));
}

Pi::Pi(const Params& p) : Controller(kName, 1, 1, 1, 0), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void Pi::do_reset(const ControllerSample&, Span m, Span) const { m[0] = 0.0; }

void Pi::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  // kp and ki: the law's own, or their scheduled values now (schedulable_parameters()).
  sample_t<double>(coefficients(),
                   {nullptr, s.gains.empty() ? nullptr : s.gains.data(), s.period_s,
                    s.measured.data(), s.reference.data()},
                   m.data(), u.data());
}

std::unique_ptr<const LaneController> Pi::do_make_lanes(std::span<const Controller* const> lanes,
                                                        LaneArch arch) const {
  return lane_sample_of<Pi>(lanes, arch);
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
