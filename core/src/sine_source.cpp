#include "vsclab/core/sources/sine_source.h"

#include <cmath>
#include <numbers>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<SineSourceParams>& SineSourceParams::schema() {
  using P = SineSourceParams;
  static const auto s = ParamSchema<P>(SineSource::kName)
                            .real("amplitude", &P::amplitude, "signal unit", Range::any(), "A")
                            .real("frequency_hz", &P::frequency_hz, "Hz", Range::positive(), "f")
                            .real("phase_rad", &P::phase_rad, "rad", Range::any(), "phase at t = 0")
                            .real("offset", &P::offset, "signal unit", Range::any(), "mean value");
  return s;
}

SineSource::SineSource(const Params& p)
    : Source(kName, 2), p_(p), omega_(2.0 * std::numbers::pi * p.frequency_hz) {
  Params::schema().validate(p_);
}

SourceValue SineSource::do_evaluate(double t) const {
  const double theta = omega_ * t + p_.phase_rad;
  const double s = std::sin(theta), c = std::cos(theta);
  return {p_.offset + p_.amplitude * s, p_.amplitude * omega_ * c,
          -p_.amplitude * omega_ * omega_ * s};
}

namespace builtin {
void register_sine_source(Catalog& c) {
  add_component<SineSource>(c.sources,
                            "sine r = offset + amplitude sin(2 pi frequency_hz t + phase_rad)");
}
}  // namespace builtin
}  // namespace vsclab
