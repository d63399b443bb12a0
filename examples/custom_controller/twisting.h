#pragma once
/// \file twisting.h
/// An out-of-tree controller: the twisting algorithm (Levant), a second-order sliding mode,
///   v = −r1 sgn(σ) − r2 sgn(σ̇),   r1 > r2 > 0,   σ the slot's sliding variable (default
///   y_measured − y_ref),
/// with σ̇ estimated by the first difference of the sampled σ. Like the 2-VSC it drives a
/// chattering-avoidance integrator. The component is this header (the parameters, the law) and
/// twisting.cpp (the parameters' units, ranges and rule, the registration; VSCLAB_PLUGIN makes it
/// a run-time plug-in as well); one CMake call, vsclab_lane_components in CMakeLists.txt, writes
/// and compiles its lane sample for the ensemble. Its name is written once, as kName.
///
/// The sample is written once, sample_t<T> over its coefficients (r1, r2): T = double for one
/// case, a SIMD batch of W cases in the ensemble (vsclab/core/lanes.h), each lane with its
/// scalar run's bits.
///
/// Describing function (vsclab/core/describing_function.h): for σ = a sin ωt, sgn σ̇ =
/// sgn cos ωt = sgn sin(ωt + π/2), so v is the sum of a relay in phase with σ and one a quarter
/// period ahead; their first harmonics give N(a) = (4/(πa)) (r1 + j r2), a phase lead of
/// atan(r2/r1). The sampled σ̇ (a first difference) lags by half a sample period.

#include <complex>
#include <memory>
#include <numbers>
#include <span>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace example {

struct TwistingParams {
  double r1 = 3000.0;  ///< [command unit] (N/s before an integrator)
  double r2 = 1500.0;  ///< [command unit], 0 < r2 < r1
  static const vsclab::ParamSchema<TwistingParams>& schema();
};

/// The names of Twisting's coefficients (coefficients.h), the class's own through its base.
struct TwistingCoefficientNames {
  enum : std::size_t { kR1, kR2, kCoefficients };
};

class Twisting final : public vsclab::Controller,
                       public vsclab::LaneCoefficients<TwistingCoefficientNames> {
 public:
  using Params = TwistingParams;
  static constexpr const char* kName = "twisting";
  explicit Twisting(const Params& p)
      : Controller(kName, 1, 1, 1, 0, vsclab::ControllerInput::SlidingVariable), p_(p) {
    set_coefficients(coefficients_of(p_));
  }
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses: what the
  /// registry gives for a parameter map without building the law.
  static Coefficients<double> coefficients_of(const Params& p) {
    Params::schema().validate(p);  // every field's range and the rule r2 < r1
    return by_name(vsclab::at<kR1>(p.r1), vsclab::at<kR2>(p.r2));
  }
  std::vector<std::string> memory_names() const override { return {"sigma_prev"}; }

  // The lane path: one sample for one case and for W lanes.
  /// v = −r1 sgn(σ) − r2 sgn(σ − σ_prev), memory m = [σ_prev]; no schedulable gains.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const vsclab::LawSample<T>& in, T* m, T* u) {
    using Ops = vsclab::lane::Ops<T>;
    const T s = in.sigma[0];
    const T ds = s - m[0];  // only its sign is used
    m[0] = s;
    u[0] = -c[kR1] * Ops::sgn(s) - c[kR2] * Ops::sgn(ds);
  }

 private:
  void do_reset(const vsclab::ControllerSample& first, vsclab::Span m,
                vsclab::Span) const override {
    m[0] = first.sigma[0];
  }
  void do_sample(const vsclab::ControllerSample& s, vsclab::Span m, vsclab::ConstSpan,
                 vsclab::Span u) const override {
    sample_t<double>(coefficients(), {s.sigma.data(), nullptr, s.period_s}, m.data(), u.data());
  }
  // In twisting.cpp: the lane units, which include this header, instantiate one architecture
  // each.
  std::unique_ptr<const vsclab::LaneController> do_make_lanes(
      std::span<const vsclab::Controller* const> lanes, vsclab::LaneArch arch) const override;
  std::optional<vsclab::DescribingFunction> do_describing_function() const override {
    const std::complex<double> r(p_.r1, p_.r2);
    return vsclab::DescribingFunction{
        "twisting", [r](double a, double) { return 4.0 / (std::numbers::pi * a) * r; }, 0.0, 0.0};
  }
  Params p_;
};

}  // namespace example
