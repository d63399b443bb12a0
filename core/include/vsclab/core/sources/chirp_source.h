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

#include <numbers>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_source.h"
#include "vsclab/core/params.h"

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

struct ChirpSourceCoefficientNames {
  enum : std::size_t { kAmplitude, kF0, kF1, kT1, kPhase, kOffset, kRate, kCoefficients };
};

class ChirpSource final : public FusedSource<ChirpSource>,
                          public LaneCoefficients<ChirpSourceCoefficientNames> {
 public:
  using Params = ChirpSourceParams;
  static constexpr const char* kName = "chirp";
  explicit ChirpSource(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// kRate is (f1 − f0) / t1 [Hz/s]. The cycles elapsed since t = 0 (∫ f), the frequency f and
  /// its rate ḟ on the three pieces: before 0 (the same in every lane), on the sweep and after
  /// it (a select where the lanes' t1 differ).
  template <class T>
  static BasicSourceValue<T> value_t(const Coefficients<T>& c, double t) {
    using Ops = lane::Ops<T>;
    T cycles = c[kF0] * t, f = c[kF0], f_dot(0.0);
    if (!(t < 0.0)) {
      const auto sweeping = T(t) < c[kT1];
      cycles = Ops::select(sweeping, T(t) * (c[kF0] + 0.5 * c[kRate] * t),
                           0.5 * (c[kF0] + c[kF1]) * c[kT1] + c[kF1] * (T(t) - c[kT1]));
      f = Ops::select(sweeping, c[kF0] + c[kRate] * t, c[kF1]);
      f_dot = Ops::select(sweeping, c[kRate], T(0.0));
    }
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    const T theta = c[kPhase] + kTwoPi * cycles;
    const T theta_dot = kTwoPi * f, theta_ddot = kTwoPi * f_dot;
    const T s = Ops::sin(theta), co = Ops::cos(theta), a = c[kAmplitude];
    return {c[kOffset] + a * s, a * theta_dot * co,
            a * (theta_ddot * co - theta_dot * theta_dot * s)};
  }

 private:
  Params p_;
};

}  // namespace vsclab
