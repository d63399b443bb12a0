#include "vsclab/plants/mass_spring_damper.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"

namespace vsclab {

const ParamSchema<MassSpringDamperParams>& MassSpringDamperParams::schema() {
  using P = MassSpringDamperParams;
  static const auto s = ParamSchema<P>(MassSpringDamper::kName)
                            .real("mass_kg", &P::mass_kg, "kg", Range::positive(), "moving mass m")
                            .real("damping_N_s_per_m", &P::damping_N_s_per_m, "N s/m",
                                  Range::non_negative(), "viscous damping c")
                            .real("stiffness_N_per_m", &P::stiffness_N_per_m, "N/m",
                                  Range::non_negative(), "spring stiffness k")
                            .real("disturbance_N", &P::disturbance_N, "N", Range::any(),
                                  "constant disturbance force d")
                            .real("x0_m", &P::x0_m, "m", Range::any(), "initial position")
                            .real("v0_m_s", &P::v0_m_s, "m/s", Range::any(), "initial velocity");
  return s;
}

MassSpringDamper::Coefficients<double> MassSpringDamper::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kDisturbance>(p.disturbance_N), at<kDamping>(p.damping_N_s_per_m),
                 at<kStiffness>(p.stiffness_N_per_m), at<kMass>(p.mass_kg));
}

MassSpringDamper::MassSpringDamper(const Params& p)
    : Base(kName, kStates, kInputs, kOutputs, false), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_mass_spring_damper(Catalog& c) {
  add_component<MassSpringDamper>(c.plants, "mass-spring-damper m x'' + c x' + k x = u + d");
}
}  // namespace builtin
}  // namespace vsclab
