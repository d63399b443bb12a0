#include "vsclab/core/sources/square_source.h"

#include <numbers>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<SquareSourceParams>& SquareSourceParams::schema() {
  using P = SquareSourceParams;
  static const auto s =
      ParamSchema<P>(SquareSource::kName)
          .real("amplitude", &P::amplitude, "signal unit", Range::any(), "A: r = offset +/- A")
          .real("frequency_hz", &P::frequency_hz, "Hz", Range::positive(), "f")
          .real("duty", &P::duty, "", Range::open(0.0, 1.0),
                "fraction of each period at offset + A")
          .real("phase_rad", &P::phase_rad, "rad", Range::any(), "phase at t = 0, 2 pi per period")
          .real("offset", &P::offset, "signal unit", Range::any(), "centre value");
  return s;
}

SquareSource::Coefficients<double> SquareSource::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kAmplitude>(p.amplitude), at<kFrequency>(p.frequency_hz), at<kDuty>(p.duty),
                 at<kPhaseCycles>(p.phase_rad / (2.0 * std::numbers::pi)), at<kOffset>(p.offset));
}

SquareSource::SquareSource(const Params& p) : FusedSource(kName, 2), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_square_source(Catalog& c) {
  add_component<SquareSource>(
      c.sources, "square wave offset +/- amplitude, frequency_hz, high for duty of each period");
}
}  // namespace builtin
}  // namespace vsclab
