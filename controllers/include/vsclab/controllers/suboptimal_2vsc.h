#pragma once
/// \file suboptimal_2vsc.h
/// The "generalized sub-optimal" second-order sliding-mode controller (2-VSC) of Bartolini,
/// Ferrara, Usai [17], as used by Allotta et al., eq. (16) and (19):
///
///   v = −V sgn(e − β e_M),    V > 0,  β ∈ (0.5, 1),    e = σ, the slot's sliding variable
///   (surface.h; default the error y_measured − y_ref),
///
/// where e_M is the most recent extremal value of e. The law is meant to drive a
/// chattering-avoidance integrator (ḟ_c = v, eq. 16), so the discontinuity acts on the
/// derivative of the actuator command and the relative degree from v to e is two.
/// Convergence in finite time with monotonically shrinking extrema needs
/// V > Φ / (γ (2β − 1)), Φ a bound of the drift of ë and γ its input gain.
///
/// Extremum detection (sampled, "first difference" as in Section III): with d_k = e_k − e_{k−1},
/// the sign of the last non-zero difference is remembered; when a non-zero d_k has the opposite
/// sign, e_{k−1} was an extremum and becomes e_M. An exactly zero difference therefore never
/// hides an extremum. e_M starts at e(0).
///
/// Memory: [e_prev, e_M, sign of the last non-zero difference].
///
/// Describing function (describing_function.h): driven by σ = a sin ωt, e_M is a after the
/// maximum at ωt = π/2 and −a after the minimum at 3π/2, so v switches to +V where
/// sin ωt = β on the way down (ωt = π − asin β) and to −V where sin ωt = −β on the way up
/// (ωt = 2π − asin β): v = −V sgn(sin(ωt + ψ)), ψ = asin β, the relay advanced by ψ, and
///   N(a) = (4V/(πa)) e^{jψ} = (4V/(πa)) (√(1 − β²) + jβ),
/// independent of ω. With the sampled first-difference detection the extremum is seen one sample
/// late, which delays the switching to −V by about one sample period.
///
/// The sample is written once, sample_t<T> over its coefficients (V, β), for one case (T =
/// double) and for W lanes of the ensemble (T a SIMD batch, lanes.h), the branches of the
/// extremum detection as selects.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct Suboptimal2VscParams {
  // A neutral magnitude (the paper's pantograph tests state V = 3000 N/s) and the usual β.
  double V = 1.0;     ///< control magnitude [command unit], N/s with the integrator
  double beta = 0.9;  ///< anticipation factor β ∈ (0.5, 1)
  static const ParamSchema<Suboptimal2VscParams>& schema();
};

/// The names of Suboptimal2Vsc's coefficients (coefficients.h), the class's own through its base.
struct Suboptimal2VscCoefficientNames {
  enum : std::size_t { kV, kBeta, kCoefficients };
};

class Suboptimal2Vsc final : public Controller,
                             public LaneCoefficients<Suboptimal2VscCoefficientNames> {
 public:
  using Params = Suboptimal2VscParams;
  static constexpr const char* kName = "vsc2";
  explicit Suboptimal2Vsc(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  std::vector<std::string> memory_names() const override { return {"e_prev", "e_M", "last_sign"}; }
  /// V and beta may follow a gain schedule (gain_schedule.h).
  std::vector<SchedulableParameter> schedulable_parameters() const override;

  // The lane path (lanes.h): one sample for one case and for W lanes.
  /// Eq. (16) with the first-difference extremum detection (above) on memory m = [e_prev, e_M,
  /// last_sign], with V and β scheduled (in.gains) or the coefficients'.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T* m, T* u) {
    using Ops = lane::Ops<T>;
    const T zero(0.0);
    const T e = in.sigma[0];
    const T d = Ops::sgn(e - m[0]);
    const auto nonzero = d != zero;
    // A non-zero difference of the other sign than the last one: e_{k-1} was an extremum.
    m[1] = Ops::select(nonzero & (m[2] != zero) & (d != m[2]), m[0], m[1]);
    m[2] = Ops::select(nonzero, d, m[2]);
    m[0] = e;
    const T V = in.gains ? in.gains[0] : c[kV];
    const T beta = in.gains ? in.gains[1] : c[kBeta];
    u[0] = -V * Ops::sgn(e - beta * m[1]);  // eq. (16)
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample& first, Span memory, Span x) const override;
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  std::optional<DescribingFunction> do_describing_function() const override;
  Params p_;
};

}  // namespace vsclab
