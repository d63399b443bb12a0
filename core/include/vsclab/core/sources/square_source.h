#pragma once
/// \file square_source.h
/// A square wave of period 1/f that is high for the fraction `duty` of each period:
///
///   p(t) = frac(f t + φ / (2π))          (the position in the period, in [0, 1)),
///   r(t) = offset + A   if p(t) < duty,
///   r(t) = offset − A   otherwise;        ṙ = r̈ = 0 almost everywhere.
///
/// With duty = 0.5 it is offset + A sgn(sin(2π f t + φ)) away from the zeros of the sine.
/// Right-continuous: at a switching instant the new level is given. derivative_order() is 2
/// with the jumps left out, as for the step.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_source.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct SquareSourceParams {
  double amplitude = 1.0;     ///< A, half the peak-to-peak swing [signal unit]
  double frequency_hz = 1.0;  ///< f > 0 [Hz]
  double duty = 0.5;          ///< fraction of the period at offset + A, in (0, 1)
  double phase_rad = 0.0;     ///< φ, shifts the wave by φ / (2π f) earlier [rad]
  double offset = 0.0;        ///< [signal unit]
  static const ParamSchema<SquareSourceParams>& schema();
};

struct SquareSourceCoefficientNames {
  enum : std::size_t { kAmplitude, kFrequency, kDuty, kPhaseCycles, kOffset, kCoefficients };
};

class SquareSource final : public FusedSource<SquareSource>,
                           public LaneCoefficients<SquareSourceCoefficientNames> {
 public:
  using Params = SquareSourceParams;
  static constexpr const char* kName = "square";
  explicit SquareSource(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// kPhaseCycles is φ / (2π), the phase in periods.
  template <class T>
  static BasicSourceValue<T> value_t(const Coefficients<T>& c, double t) {
    using Ops = lane::Ops<T>;
    const T periods = c[kFrequency] * t + c[kPhaseCycles];
    const T position = periods - Ops::floor(periods);
    const T level = Ops::select(position < c[kDuty], c[kAmplitude], Ops::neg(c[kAmplitude]));
    return {c[kOffset] + level, T(0.0), T(0.0)};
  }

 private:
  Params p_;
};

}  // namespace vsclab
