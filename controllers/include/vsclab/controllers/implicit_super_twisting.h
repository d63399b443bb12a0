#pragma once
/// \file implicit_super_twisting.h
/// Super-twisting control discretized implicitly (backward Euler): Brogliato, Polyakov & Efimov,
/// "The implicit discretization of the super-twisting sliding-mode control algorithm", IEEE TAC
/// 65(8), 2020.
///
/// Nominal model of the slot's σ (surface.h): σ̇ = g (u − u0) + d, g the input gain of σ (see
/// implicit_first_order_smc.h). The continuous law u = u0 − λ|σ|^½ sgn σ + w, ẇ = −α sgn σ,
/// stepped by backward Euler over one sample period T on the nominal model, is
///
///   σ̃_{k+1} = σ_k + T g v_k,   v_k = u_k − u0 = −λ |σ̃_{k+1}|^½ sgn σ̃_{k+1} + w_{k+1},
///   w_{k+1} = w_k − T α s,      s ∈ Sgn(σ̃_{k+1}).
///
/// Eliminating v and w gives one scalar generalized equation in σ̃ = σ̃_{k+1}:
///
///   σ̃ + a |σ̃|^½ sgn σ̃ + b Sgn(σ̃) ∋ z,   z = σ_k + T g w_k,  a = T g λ,  b = T² g α,
///
/// whose left side is maximal monotone (strictly increasing plus b Sgn, a, b > 0): one solution
/// for every z,
///   |z| ≤ b:  σ̃ = 0, s = z / b, hence w_{k+1} = v_k = −σ_k / (T g);
///   |z| > b:  σ̃ = sgn(z) r², r > 0 the root of r² + a r + b − |z| = 0,
///             r = 2 (|z| − b) / (a + √(a² + 4 (|z| − b))),  s = sgn z,
///             w_{k+1} = w_k − T α sgn z,  v_k = −λ r sgn z + w_{k+1}.
/// In both cases v_k = (σ̃ − σ_k)/(T g), and the two branches meet at |z| = b (r = 0).
///
/// With the perfect gain the true σ_{k+1} = σ̃_{k+1} + ∫ d over the sample. In the first branch
/// (the discrete sliding set) σ_{k+1} = ∫ d, so |σ| ≤ T sup|d| and the command is smooth; the law
/// stays there while |z_k| = |∫ d over the last sample − ∫ d over the one before| ≤ T² g α, i.e.
/// for T² sup|ḋ| ≤ T² g α: the continuous law's condition α > sup|ḋ| / g. Note the accuracy is
/// first order in T (O(T), like smc1_implicit), not the O(T²) of the explicit super-twisting:
/// the integral state does not anticipate the perturbation over the coming sample.
///
/// Gains as super_twisting (λ = 1.5 √C, α = 1.1 C when 0). Memory: [w]; no state.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct ImplicitSuperTwistingParams {
  // Neutral defaults (see super_twisting.h; g = 1); the pantograph's studies state theirs
  // (C = 1e5, g = C·B1 = 5000/7.6, u0 = -40 N).
  double C = 1.0;       ///< bound of the perturbation's derivative [command unit / s]
  double lambda = 0.0;  ///< [command unit / output unit^½]; 0: 1.5 √C
  double alpha = 0.0;   ///< [command unit / s]; 0: 1.1 C
  double g = 1.0;       ///< nominal input gain of σ [σ unit / (s command unit)]
  double u0 = 0.0;      ///< constant offset [command unit]
  static const ParamSchema<ImplicitSuperTwistingParams>& schema();
};

/// The names of ImplicitSuperTwisting's coefficients (coefficients.h).
struct ImplicitSuperTwistingCoefficientNames {
  enum : std::size_t { kLambda, kAlpha, kG, kU0, kCoefficients };
};

class ImplicitSuperTwisting final : public Controller,
                                    public LaneCoefficients<ImplicitSuperTwistingCoefficientNames> {
 public:
  using Params = ImplicitSuperTwistingParams;
  static constexpr const char* kName = "super_twisting_implicit";
  explicit ImplicitSuperTwisting(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  double lambda() const { return coefficients()[kLambda]; }
  double alpha() const { return coefficients()[kAlpha]; }
  std::vector<std::string> memory_names() const override { return {"w"}; }

  // The lane path (lanes.h): one sample for one case and for W lanes (memory m = [w]).
  /// The generalized equation's solution (above), its two branches computed and selected on
  /// |z| ≤ b: the second's root is NaN where the first is taken, and is not selected there.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T* m, T* u) {
    using Ops = lane::Ops<T>;
    const T period(in.period_s);
    const T sigma = in.sigma[0], tg = period * c[kG];
    const T z = sigma + tg * m[0];
    const T a = tg * c[kLambda], b = tg * period * c[kAlpha];
    const auto on_set = Ops::abs(z) <= b;
    // |z| ≤ b: σ̃ = 0, w_{k+1} = v_k = −σ_k / (T g).
    const T v_set = Ops::neg(sigma) / tg;
    // |z| > b: σ̃ = sgn(z) r², w_{k+1} = w_k − T α sgn z, v_k = −λ r sgn z + w_{k+1}.
    const T excess = Ops::abs(z) - b, sz = Ops::sgn(z);
    const T r = T(2.0) * excess / (a + Ops::sqrt(a * a + T(4.0) * excess));  // |σ̃|^½, no cancel
    const T w_off = m[0] - c[kAlpha] * period * sz;
    const T v_off = Ops::neg(c[kLambda]) * r * sz + w_off;
    m[0] = Ops::select(on_set, v_set, w_off);
    u[0] = c[kU0] + Ops::select(on_set, v_set, v_off);
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample&, Span memory, Span) const override { memory[0] = 0.0; }
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  Params p_;
};

}  // namespace vsclab
