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

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct SineSourceParams {
  double amplitude = 1.0;     ///< A [signal unit]
  double frequency_hz = 1.0;  ///< f > 0 [Hz]
  double phase_rad = 0.0;     ///< φ [rad]
  double offset = 0.0;        ///< [signal unit]
  static const ParamSchema<SineSourceParams>& schema();
};

class SineSource final : public Source {
 public:
  using Params = SineSourceParams;
  static constexpr const char* kName = "sine";
  explicit SineSource(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  SourceValue do_evaluate(double t) const override;
  Params p_;
  double omega_;  ///< 2π frequency_hz [rad/s]
};

}  // namespace vsclab
