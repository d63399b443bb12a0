// An out-of-tree controller: the twisting algorithm (Levant), a second-order sliding mode,
//   v = −r1 sgn(σ) − r2 sgn(σ̇),   r1 > r2 > 0,   σ the slot's sliding variable (default
//   y_measured − y_ref),
// with σ̇ estimated by the first difference of the sampled σ. Like the 2-VSC it drives a
// chattering-avoidance integrator. The whole component — parameters with units, ranges and the
// rule between them, the law, and its registration — is this one file; VSCLAB_PLUGIN makes the
// same file a run-time plug-in as well. Its name is written once, as kName.
//
// Describing function (vsclab/core/describing_function.h): for σ = a sin ωt, sgn σ̇ =
// sgn cos ωt = sgn sin(ωt + π/2), so v is the sum of a relay in phase with σ and one a quarter
// period ahead; their first harmonics give N(a) = (4/(πa)) (r1 + j r2), a phase lead of
// atan(r2/r1). The sampled σ̇ (a first difference) lags by half a
// sample period.

#include <complex>
#include <numbers>

#include "vsclab/core/catalog.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"
#include "vsclab/core/plugin.h"  // add_component and the plug-in entry point
#include "vsclab/core/sign.h"

namespace example {

struct TwistingParams {
  double r1 = 3000.0;  ///< [command unit] (N/s before an integrator)
  double r2 = 1500.0;  ///< [command unit], 0 < r2 < r1
  static const vsclab::ParamSchema<TwistingParams>& schema();
};

class Twisting final : public vsclab::Controller {
 public:
  using Params = TwistingParams;
  static constexpr const char* kName = "twisting";
  explicit Twisting(const Params& p)
      : Controller(kName, 1, 1, 1, 0, vsclab::ControllerInput::SlidingVariable), p_(p) {
    Params::schema().validate(p_);  // every field's range and the rule r2 < r1
  }
  std::vector<std::string> memory_names() const override { return {"sigma_prev"}; }

 private:
  void do_reset(const vsclab::ControllerSample& first, vsclab::Span m,
                vsclab::Span) const override {
    m[0] = first.sigma[0];
  }
  void do_sample(const vsclab::ControllerSample& s, vsclab::Span m, vsclab::ConstSpan,
                 vsclab::Span u) const override {
    const double sigma = s.sigma[0];
    const double dsigma = sigma - m[0];  // only its sign is used
    m[0] = sigma;
    u[0] = -p_.r1 * vsclab::sgn(sigma) - p_.r2 * vsclab::sgn(dsigma);
  }
  std::optional<vsclab::DescribingFunction> do_describing_function() const override {
    const std::complex<double> r(p_.r1, p_.r2);
    return vsclab::DescribingFunction{
        "twisting", [r](double a, double) { return 4.0 / (std::numbers::pi * a) * r; }, 0.0, 0.0};
  }
  Params p_;
};

const vsclab::ParamSchema<TwistingParams>& TwistingParams::schema() {
  using P = TwistingParams;
  static const auto s =
      vsclab::ParamSchema<P>(Twisting::kName)
          .real("r1", &P::r1, "command unit", vsclab::Range::positive(), "gain on sgn(sigma)")
          .real("r2", &P::r2, "command unit", vsclab::Range::positive(), "gain on sgn(dsigma/dt)")
          .rule("r2 < r1", {"r2", "r1"}, [](const P& p) { return p.r2 < p.r1; });
  return s;
}

/// Adds the example's components to a catalog (called directly when linked, or by the plug-in
/// entry point below when loaded with `vsclab --plugin`).
void register_twisting(vsclab::Catalog& catalog) {
  vsclab::add_component<Twisting>(
      catalog.controllers, "twisting algorithm v = -r1 sgn(e) - r2 sgn(de/dt) (example plug-in)");
}

}  // namespace example

VSCLAB_PLUGIN(example::register_twisting)
