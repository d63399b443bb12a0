#include "vsclab/core/sources/sine_source.h"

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

SineSource::Coefficients<double> SineSource::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kAmplitude>(p.amplitude), at<kOmega>(2.0 * std::numbers::pi * p.frequency_hz),
                 at<kPhase>(p.phase_rad), at<kOffset>(p.offset));
}

SineSource::SineSource(const Params& p) : FusedSource(kName, 2), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_sine_source(Catalog& c) {
  add_component<SineSource>(c.sources,
                            "sine r = offset + amplitude sin(2 pi frequency_hz t + phase_rad)");
}
}  // namespace builtin
}  // namespace vsclab
