#include "vsclab/core/actuators/ideal_gain.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"

namespace vsclab {

const ParamSchema<IdealGainParams>& IdealGainParams::schema() {
  static const auto s = ParamSchema<IdealGainParams>(IdealGain::kName)
                            .real("gain", &IdealGainParams::gain, "output unit / command unit",
                                  Range::any(), "gain K: f = K u");
  return s;
}

IdealGain::Coefficients<double> IdealGain::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kGain>(p.gain));
}

IdealGain::IdealGain(const Params& p) : Base(kName, 0, 1, 1, true), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_ideal_gain(Catalog& c) {
  add_component<IdealGain>(c.actuators, "ideal actuator f = K u, no dynamics (paper Test 1)");
}
}  // namespace builtin
}  // namespace vsclab
