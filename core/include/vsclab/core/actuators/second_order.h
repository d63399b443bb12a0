#pragma once
/// \file second_order.h
/// Second-order actuator, eq. (6) of the paper:
///
///   f̈ + 2ζω_n ḟ + ω_n² f = ω_n² K u,     states x = [f, ḟ], output f.
///
/// G(s) = K ω_n² / (s² + 2ζω_n s + ω_n²). For ζ < 1/√2 the magnitude peaks at
/// ω_r = ω_n √(1 − 2ζ²) with |G| = K / (2ζ√(1 − ζ²)). The paper's wire actuator:
/// ω_n = 508.0354 rad/s, ζ = 0.1772, K = 1 (peak ≈ 2.868, +9.15 dB, at 491.8 rad/s), which the
/// pantograph's studies state. The defaults are neutral: ω_n = 1 rad/s and ζ = 1/√2 (the
/// Butterworth damping: no resonance peak, |G(jω_n)| = 1/√2).

#include <algorithm>
#include <numbers>

#include "vsclab/core/actuator.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct SecondOrderActuatorParams {
  double omega_n_rad_s = 1.0;               ///< natural frequency ω_n [rad/s]
  double zeta = std::numbers::sqrt2 / 2.0;  ///< damping ratio ζ
  double gain = 1.0;                        ///< static gain K
  static const ParamSchema<SecondOrderActuatorParams>& schema();
};

/// The names of SecondOrderActuator's coefficients (coefficients.h), the class's own through its
/// base.
struct SecondOrderActuatorCoefficientNames {
  enum : std::size_t { kOmega, kZeta, kGain, kCoefficients };
};

class SecondOrderActuator final : public FusedBlock<SecondOrderActuator, Actuator>,
                                  public LaneCoefficients<SecondOrderActuatorCoefficientNames> {
 public:
  using Params = SecondOrderActuatorParams;
  static constexpr const char* kName = "second_order";
  explicit SecondOrderActuator(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run: zero.
  static void initial_state_of(const Params&, Span x0) { std::fill(x0.begin(), x0.end(), 0.0); }
  const Params& params() const { return p_; }
  std::vector<std::string> state_names() const override { return {"f", "f_dot"}; }
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// y = f, f̈ = ω_n² (K u − f) − 2 ζ ω_n ḟ (`y` or `dx` null when not wanted).
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    if (y) y[0] = x[0];
    if (!dx) return;
    const T w = c[kOmega];
    dx[0] = x[1];
    dx[1] = w * w * (c[kGain] * u[0] - x[0]) - 2.0 * c[kZeta] * w * x[1];
  }

 private:
  Params p_;
};

}  // namespace vsclab
