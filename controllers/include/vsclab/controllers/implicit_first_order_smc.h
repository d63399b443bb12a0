#pragma once
/// \file implicit_first_order_smc.h
/// First-order sliding-mode control discretized implicitly (backward Euler): Acary & Brogliato,
/// "Implicit Euler numerical scheme and chattering-free implementation of sliding mode systems",
/// Syst. Control Lett. 59 (2010); Huber, Acary & Brogliato, IEEE TAC 61 (2016).
///
/// The law acts on the slot's sliding variable σ (surface.h), whose nominal model is
/// σ̇ = g (u − u0) + d with g the input gain of σ (1 for ẋ2 = u + d with σ = x2 + c x1;
/// C·B1 = b1/m2 = 657.9 s⁻¹ for the pantograph's contact force under the wire force) and d an
/// unknown perturbation. Over one sample period T the backward-Euler step of the nominal loop
/// σ̇ = −g K Sgn(σ) is the generalized equation in σ_{k+1}
///
///   σ_{k+1} = σ_k + T g (u_k − u0),   u_k − u0 ∈ −K Sgn(σ_{k+1}),
///   i.e.  σ_{k+1} + T g K Sgn(σ_{k+1}) ∋ σ_k,
///
/// whose unique solution (Sgn is maximal monotone, T g K > 0) is the projection
///
///   u_k = u0 − K proj_[−1,1]( σ_k / (T g K) ):
///   |σ_k| ≤ T g K:  u_k = u0 − σ_k / (T g),   σ_{k+1} = 0 (the set-valued Sgn(0) selects the
///                    value that lands on the surface: a discrete equivalent control);
///   |σ_k| > T g K:  u_k = u0 − K sgn σ_k,     σ_{k+1} = σ_k − T g K sgn σ_k (the relay).
///
/// With the perfect gain and |d| ≤ D < g K, σ_{k+1} = ∫ d over the sample (|σ| ≤ T D), and
/// u_k − u0 = −(mean of d over the last sample)/g: the equivalent control, half a sample late; the
/// command stops switching. In its linear zone the law is the proportional u = u0 − σ/(T g), so a
/// wrong g acts as a wrong T: with the plant's true gain g*, σ is multiplied by 1 − g*/g each
/// sample; g > g*/2 is stable (σ ≈ (g/g*) ∫ d, a bias), g ≤ g*/2 brings the chattering back.
/// g > 0: for a σ whose input gain is negative, change the surface's sign.
///
/// This is a separate controller, not a `discretization` key of smc1: it needs the model gain g
/// that the explicit law has no use for, and has no boundary layer φ (its linear zone, |σ| ≤ TgK,
/// is set by the sampling), so each law's schema lists only what it reads, and smc1 is untouched.
/// No memory, no state; T is the controller's sample period (ControllerSample::period_s).

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct ImplicitFirstOrderSmcParams {
  // Neutral defaults (ẋ2 = u + d with σ = x2 + c x1: g = 1); the pantograph's studies state
  // theirs (K = 200 N, g = C·B1 = 5000/7.6, u0 = -40 N).
  double K = 1.0;   ///< switching gain [command unit]
  double g = 1.0;   ///< nominal input gain of σ [σ unit / (s command unit)]
  double u0 = 0.0;  ///< constant offset [command unit]
  static const ParamSchema<ImplicitFirstOrderSmcParams>& schema();
};

/// The names of ImplicitFirstOrderSmc's coefficients (coefficients.h).
struct ImplicitFirstOrderSmcCoefficientNames {
  enum : std::size_t { kK, kG, kU0, kCoefficients };
};

class ImplicitFirstOrderSmc final : public Controller,
                                    public LaneCoefficients<ImplicitFirstOrderSmcCoefficientNames> {
 public:
  using Params = ImplicitFirstOrderSmcParams;
  static constexpr const char* kName = "smc1_implicit";
  explicit ImplicitFirstOrderSmc(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }

  // The lane path (lanes.h): one sample for one case and for W lanes.
  /// u = u0 − K proj_[−1,1](σ / (T g K)), the projection as std::clamp compares.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T*, T* u) {
    const T width = T(in.period_s) * c[kG] * c[kK];  // T g K: the linear zone of σ_k
    u[0] = c[kU0] - c[kK] * lane::clamp(in.sigma[0] / width, T(-1.0), T(1.0));
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample&, Span, Span) const override {}
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  Params p_;
};

}  // namespace vsclab
