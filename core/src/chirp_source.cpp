#include "vsclab/core/sources/chirp_source.h"

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<ChirpSourceParams>& ChirpSourceParams::schema() {
  using P = ChirpSourceParams;
  static const auto s =
      ParamSchema<P>(ChirpSource::kName)
          .real("amplitude", &P::amplitude, "signal unit", Range::any(), "A")
          .real("f0_hz", &P::f0_hz, "Hz", Range::positive(), "frequency at t = 0")
          .real("f1_hz", &P::f1_hz, "Hz", Range::positive(),
                "frequency reached at t1_s, held after it (continuous phase)")
          .real("t1_s", &P::t1_s, "s", Range::positive(), "duration of the linear sweep")
          .real("phase_rad", &P::phase_rad, "rad", Range::any(), "phase at t = 0")
          .real("offset", &P::offset, "signal unit", Range::any(), "mean value");
  return s;
}

ChirpSource::Coefficients<double> ChirpSource::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kAmplitude>(p.amplitude), at<kF0>(p.f0_hz), at<kF1>(p.f1_hz), at<kT1>(p.t1_s),
                 at<kPhase>(p.phase_rad), at<kOffset>(p.offset),
                 at<kRate>((p.f1_hz - p.f0_hz) / p.t1_s));
}

ChirpSource::ChirpSource(const Params& p) : FusedSource(kName, 2), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_chirp_source(Catalog& c) {
  add_component<ChirpSource>(c.sources,
                             "linear chirp from f0_hz at t = 0 to f1_hz at t1_s, f1_hz after");
}
}  // namespace builtin
}  // namespace vsclab
