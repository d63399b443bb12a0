#include "vsclab/controllers/passive.h"

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<PassiveParams>& PassiveParams::schema() {
  static const auto s =
      ParamSchema<PassiveParams>(Passive::kName)
          .real("u0", &PassiveParams::u0, "command unit", Range::any(), "constant command");
  return s;
}

Passive::Coefficients<double> Passive::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kU0>(p.u0));
}

Passive::Passive(const Params& p) : Controller(kName, 1, 1, 0, 0), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void Passive::do_sample(const ControllerSample& s, Span, ConstSpan, Span u) const {
  sample_t<double>(coefficients(), {nullptr, nullptr, s.period_s}, nullptr, u.data());
}

std::unique_ptr<const LaneController> Passive::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<Passive>(lanes, arch);
}

namespace builtin {
void register_passive(Catalog& c) {
  add_component<Passive>(c.controllers, "constant command u = u0 (no control)");
}
}  // namespace builtin
}  // namespace vsclab
