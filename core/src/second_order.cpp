#include "vsclab/core/actuators/second_order.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"

namespace vsclab {

const ParamSchema<SecondOrderActuatorParams>& SecondOrderActuatorParams::schema() {
  static const auto s =
      ParamSchema<SecondOrderActuatorParams>(SecondOrderActuator::kName)
          .real("omega_n_rad_s", &SecondOrderActuatorParams::omega_n_rad_s, "rad/s",
                Range::positive(), "natural frequency omega_n, eq. (6)")
          .real("zeta", &SecondOrderActuatorParams::zeta, "", Range::non_negative(),
                "damping ratio zeta, eq. (6)")
          .real("gain", &SecondOrderActuatorParams::gain, "output unit / command unit",
                Range::any(), "static gain K_a, eq. (6)");
  return s;
}

SecondOrderActuator::Coefficients<double> SecondOrderActuator::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kOmega>(p.omega_n_rad_s), at<kZeta>(p.zeta), at<kGain>(p.gain));
}

SecondOrderActuator::SecondOrderActuator(const Params& p) : Base(kName, 2, 1, 1, false), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_second_order(Catalog& c) {
  add_component<SecondOrderActuator>(
      c.actuators, "second-order actuator f'' + 2 zeta w f' + w^2 f = w^2 K u (eq. 6)");
}
}  // namespace builtin
}  // namespace vsclab
