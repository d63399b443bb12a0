#pragma once
/// \file sine_source.h
/// A sine wave, with its derivatives in closed form:
///
///   r(t) = offset + A sin(ω t + φ),   ω = 2π frequency_hz,
///   ṙ(t) = A ω cos(ω t + φ),
///   r̈(t) = −A ω² sin(ω t + φ).
///
/// derivative_order() is 2. The textbook tracking reference r(t) = sin t is amplitude = 1,
/// frequency_hz = 1/(2π).

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_source.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct SineSourceParams {
  double amplitude = 1.0;     ///< A [signal unit]
  double frequency_hz = 1.0;  ///< f > 0 [Hz]
  double phase_rad = 0.0;     ///< φ [rad]
  double offset = 0.0;        ///< [signal unit]
  static const ParamSchema<SineSourceParams>& schema();
};

struct SineSourceCoefficientNames {
  enum : std::size_t { kAmplitude, kOmega, kPhase, kOffset, kCoefficients };
};

class SineSource final : public FusedSource<SineSource>,
                         public LaneCoefficients<SineSourceCoefficientNames> {
 public:
  using Params = SineSourceParams;
  static constexpr const char* kName = "sine";
  explicit SineSource(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// kOmega is ω = 2π frequency_hz [rad/s].
  template <class T>
  static BasicSourceValue<T> value_t(const Coefficients<T>& c, double t) {
    using Ops = lane::Ops<T>;
    const T a = c[kAmplitude], omega = c[kOmega];
    const T theta = omega * t + c[kPhase];
    const T s = Ops::sin(theta), co = Ops::cos(theta);
    return {c[kOffset] + a * s, a * omega * co, Ops::neg(a) * omega * omega * s};
  }

 private:
  Params p_;
};

}  // namespace vsclab
