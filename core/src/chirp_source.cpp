#include "vsclab/core/sources/chirp_source.h"

#include <cmath>
#include <numbers>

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

ChirpSource::ChirpSource(const Params& p) : Source(kName, 2), p_(p) {
  Params::schema().validate(p_);
  rate_hz_per_s_ = (p_.f1_hz - p_.f0_hz) / p_.t1_s;
}

SourceValue ChirpSource::do_evaluate(double t) const {
  // Cycles elapsed since t = 0 (∫ f), the frequency f and its rate ḟ, on the three pieces.
  double cycles, f, f_dot = 0.0;
  if (t < 0.0) {
    cycles = p_.f0_hz * t, f = p_.f0_hz;
  } else if (t < p_.t1_s) {
    cycles = t * (p_.f0_hz + 0.5 * rate_hz_per_s_ * t);
    f = p_.f0_hz + rate_hz_per_s_ * t, f_dot = rate_hz_per_s_;
  } else {
    cycles = 0.5 * (p_.f0_hz + p_.f1_hz) * p_.t1_s + p_.f1_hz * (t - p_.t1_s), f = p_.f1_hz;
  }
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double theta = p_.phase_rad + kTwoPi * cycles;
  const double theta_dot = kTwoPi * f, theta_ddot = kTwoPi * f_dot;
  const double s = std::sin(theta), c = std::cos(theta), a = p_.amplitude;
  return {p_.offset + a * s, a * theta_dot * c, a * (theta_ddot * c - theta_dot * theta_dot * s)};
}

namespace builtin {
void register_chirp_source(Catalog& c) {
  add_component<ChirpSource>(c.sources,
                             "linear chirp from f0_hz at t = 0 to f1_hz at t1_s, f1_hz after");
}
}  // namespace builtin
}  // namespace vsclab
