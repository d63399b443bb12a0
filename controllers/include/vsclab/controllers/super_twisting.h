#pragma once
/// \file super_twisting.h
/// Super-twisting algorithm (Levant [21]), sampled with period T:
///
///   u = u0 − λ |σ|^½ sgn σ + w,   w_{k+1} = w_k − α T sgn σ_k,   σ the slot's sliding variable
///   (surface.h; default σ = y_measured − y_ref),
///
/// a second-order sliding mode for a relative-degree-one σ with a continuous control. With
/// |d/dt of the perturbation| ≤ C, the usual gains are λ = 1.5 √C, α = 1.1 C (defaults when
/// lambda or alpha is 0). Memory: [w].
///
/// Describing function (describing_function.h), the sum of its two terms' for σ = a sin ωt:
///  - λ|σ|^½ sgn σ, odd and memoryless: N1 = (λ/(πa)) ∫₀^{2π} |a sin θ|^½ sgn(sin θ) sin θ dθ
///    = (4λ/(π√a)) ∫₀^{π/2} sin^{3/2}θ dθ = κ λ/√a, κ = 2Γ(5/4)/(√π Γ(7/4)) ≈ 1.1128;
///  - w = −α ∫ sgn σ dt: the square wave's first harmonic (4/π) sin ωt, integrated, gives
///    −(4α/(πω)) (−cos ωt), a lag of π/2 behind the relay: N2 = −j 4α/(πaω).
///   N(a, ω) = κ λ/√a − j 4α/(π a ω)       (Boiko and Fridman, 2005),
/// amplitude- and frequency-dependent; offset u0. The sampled w (updated after u) lags by
/// half a sample period.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

/// The gains of the super-twisting laws (this one and super_twisting_implicit): λ and α as
/// given, or where 0 the usual λ = 1.5 √C, α = 1.1 C for |d/dt of the perturbation| ≤ C.
struct SuperTwistingGains {
  double lambda;  ///< [command unit / output unit^½]
  double alpha;   ///< [command unit / s]
};
SuperTwistingGains super_twisting_gains(double C, double lambda, double alpha);

/// `s` with the parameters C, lambda and alpha that both super-twisting laws read (the same
/// names, units, rules and docs), for a parameter struct P that has those members.
template <class P>
ParamSchema<P> with_super_twisting_gains(ParamSchema<P> s) {
  s.real("C", &P::C, "command unit/s", Range::positive(), "bound of the perturbation's derivative")
      .real("lambda", &P::lambda, "command unit/output unit^0.5", Range::non_negative(),
            "gain of |e|^1/2; 0: 1.5 sqrt(C)")
      .real("alpha", &P::alpha, "command unit/s", Range::non_negative(), "integral gain; 0: 1.1 C");
  return s;
}

struct SuperTwistingParams {
  // Neutral defaults: C = 1 (λ = 1.5, α = 1.1), no offset; the pantograph's studies state
  // theirs (C = 1e5, u0 = -40 N).
  double C = 1.0;       ///< bound of the perturbation's derivative [command unit / s]
  double lambda = 0.0;  ///< [command unit / output unit^½]; 0: 1.5 √C
  double alpha = 0.0;   ///< [command unit / s]; 0: 1.1 C
  double u0 = 0.0;      ///< constant offset [command unit]
  static const ParamSchema<SuperTwistingParams>& schema();
};

/// The names of SuperTwisting's coefficients (coefficients.h), the class's own through its base.
struct SuperTwistingCoefficientNames {
  enum : std::size_t { kU0, kLambda, kAlpha, kCoefficients };
};

class SuperTwisting final : public Controller,
                            public LaneCoefficients<SuperTwistingCoefficientNames> {
 public:
  using Params = SuperTwistingParams;
  static constexpr const char* kName = "super_twisting";
  explicit SuperTwisting(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  double lambda() const { return coefficients()[kLambda]; }
  double alpha() const { return coefficients()[kAlpha]; }
  std::vector<std::string> memory_names() const override { return {"w"}; }

  // The lane path (lanes.h): one sample for one case and for W lanes.
  /// u = u0 − λ |σ|^½ sgn σ + w, then w ← w − α T sgn σ (memory m = [w]).
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T* m, T* u) {
    using Ops = lane::Ops<T>;
    const T sigma = in.sigma[0];
    const T sg = Ops::sgn(sigma);
    u[0] = c[kU0] - c[kLambda] * Ops::sqrt(Ops::abs(sigma)) * sg + m[0];
    m[0] -= c[kAlpha] * T(in.period_s) * sg;
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample&, Span memory, Span) const override { memory[0] = 0.0; }
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  std::optional<DescribingFunction> do_describing_function() const override;
  Params p_;
};

}  // namespace vsclab
