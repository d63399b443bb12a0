#pragma once
/// \file first_order_smc.h
/// Classical first-order sliding-mode control (Utkin [12]):
///
///   u = u0 − K sgn(σ)          (phi = 0)
///   u = u0 − K sat(σ / phi)    (boundary layer, phi > 0)
///
/// σ is the slot's sliding variable (surface.h): by default the error e = y_measured − y_ref,
/// or e.g. σ = ė + λ e on a measured state (a `linear` surface).
///
/// For the pantograph σ has relative degree one from the wire force (C B1 = b1/m2 ≠ 0), so the
/// law drives the actuator command directly, as a classical SMC would; u0 is the static wire force
/// (F − y_ref). With a sampled relay the sliding accuracy is first order in the sample period,
/// |σ| = O(T); an unmodelled resonant actuator turns the switching into a limit cycle (the paper's
/// motivation for the 2-VSC).
///
/// Describing function (describing_function.h): the relay's N(a) = 4K/(πa) for phi = 0, the
/// saturation's for phi > 0 (K/phi inside the layer); offset u0. The relay is the law to which
/// the LPRS applies (analysis/lprs.h).

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct FirstOrderSmcParams {
  // Neutral defaults for any plant (a unit gain, no offset); the pantograph's studies state
  // theirs (K = 200 N, u0 = -40 N, the static wire force).
  double K = 1.0;    ///< switching gain [command unit]
  double phi = 0.0;  ///< boundary-layer width [output unit]; 0: pure sign
  double u0 = 0.0;   ///< constant offset [command unit]
  static const ParamSchema<FirstOrderSmcParams>& schema();
};

/// The names of FirstOrderSmc's coefficients (coefficients.h), the class's own through its base.
struct FirstOrderSmcCoefficientNames {
  enum : std::size_t { kK, kPhi, kU0, kCoefficients };
};

class FirstOrderSmc final : public Controller,
                            public LaneCoefficients<FirstOrderSmcCoefficientNames> {
 public:
  using Params = FirstOrderSmcParams;
  static constexpr const char* kName = "smc1";
  explicit FirstOrderSmc(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// K may follow a gain schedule (gain_schedule.h).
  std::vector<SchedulableParameter> schedulable_parameters() const override;

  // The lane path (lanes.h): one sample for one case and for W lanes.
  /// u = u0 − K sw, sw = clamp(σ/φ, −1, 1) for φ > 0 (std::clamp's comparisons), sgn(σ) for φ = 0;
  /// K scheduled (in.gains) or the coefficient's.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T*, T* u) {
    using Ops = lane::Ops<T>;
    const T one(1.0), minus_one(-1.0);
    const T sigma = in.sigma[0];
    const T x = sigma / c[kPhi];  // not read where φ = 0
    const T sat = lane::clamp(x, minus_one, one);
    const T sw = Ops::select(c[kPhi] > T(0.0), sat, Ops::sgn(sigma));
    const T K = in.gains ? in.gains[0] : c[kK];
    u[0] = c[kU0] - K * sw;
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample&, Span, Span) const override {}
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  std::optional<DescribingFunction> do_describing_function() const override;
  Params p_;
};

}  // namespace vsclab
