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

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct SquareSourceParams {
  double amplitude = 1.0;     ///< A, half the peak-to-peak swing [signal unit]
  double frequency_hz = 1.0;  ///< f > 0 [Hz]
  double duty = 0.5;          ///< fraction of the period at offset + A, in (0, 1)
  double phase_rad = 0.0;     ///< φ, shifts the wave by φ / (2π f) earlier [rad]
  double offset = 0.0;        ///< [signal unit]
  static const ParamSchema<SquareSourceParams>& schema();
};

class SquareSource final : public Source {
 public:
  using Params = SquareSourceParams;
  static constexpr const char* kName = "square";
  explicit SquareSource(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  SourceValue do_evaluate(double t) const override;
  Params p_;
};

}  // namespace vsclab
