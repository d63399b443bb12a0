#pragma once
/// \file chirp_source.h
/// A linear chirp: a sine whose frequency sweeps linearly from f0_hz at t = 0 to f1_hz at t1_s,
/// then stays at f1_hz:
///
///   f(t) = f0 + (f1 − f0) t / t1   for 0 ≤ t ≤ t1;   f1 for t > t1;   f0 for t < 0,
///   θ(t) = φ + 2π ∫₀ᵗ f(τ) dτ      (= φ + 2π (f0 t + (f1 − f0) t² / (2 t1)) on the sweep),
///   r(t) = offset + A sin θ(t),
///   ṙ(t) = A θ̇ cos θ,   r̈(t) = A (θ̈ cos θ − θ̇² sin θ),   θ̇ = 2π f(t), θ̈ = 2π (f1 − f0)/t1
///   on the sweep and 0 outside it.
///
/// After t1 the frequency is held at f1 with a continuous phase, so r and ṙ are continuous
/// everywhere; r̈ jumps at t = 0 and t = t1 (θ̈ switches on and off). derivative_order() is 2
/// with those two instants left out (the right-hand value of r̈ is given there).

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct ChirpSourceParams {
  double amplitude = 1.0;  ///< A [signal unit]
  double f0_hz = 0.1;      ///< frequency at t = 0, > 0 [Hz]
  double f1_hz = 10.0;     ///< frequency reached at t1_s and held after, > 0 [Hz]
  double t1_s = 10.0;      ///< duration of the sweep, > 0 [s]
  double phase_rad = 0.0;  ///< φ, the phase at t = 0 [rad]
  double offset = 0.0;     ///< [signal unit]
  static const ParamSchema<ChirpSourceParams>& schema();
};

class ChirpSource final : public Source {
 public:
  using Params = ChirpSourceParams;
  static constexpr const char* kName = "chirp";
  explicit ChirpSource(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  SourceValue do_evaluate(double t) const override;
  Params p_;
  double rate_hz_per_s_;  ///< (f1 − f0) / t1
};

}  // namespace vsclab
