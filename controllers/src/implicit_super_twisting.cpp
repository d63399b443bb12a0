#include "vsclab/controllers/implicit_super_twisting.h"

#include <cassert>
#include <cmath>

#include "vsclab/controllers/super_twisting.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/sign.h"

namespace vsclab {

const ParamSchema<ImplicitSuperTwistingParams>& ImplicitSuperTwistingParams::schema() {
  using P = ImplicitSuperTwistingParams;
  static const auto s =
      with_super_twisting_gains(ParamSchema<P>(ImplicitSuperTwisting::kName))
          .real("g", &P::g, "sigma unit/(s command unit)", Range::positive(),
                "nominal input gain of sigma (sigma' = g u + d): 1 for the double integrator, "
                "C B1 = b1/m2 for the pantograph")
          .real("u0", &P::u0, "command unit", Range::any(), "constant command offset");
  return s;
}

ImplicitSuperTwisting::ImplicitSuperTwisting(const Params& p)
    : Controller(kName, 1, 1, 1, 0, ControllerInput::SlidingVariable), p_(p) {
  Params::schema().validate(p_);
  const SuperTwistingGains gains = super_twisting_gains(p_.C, p_.lambda, p_.alpha);
  lambda_ = gains.lambda;
  alpha_ = gains.alpha;
}

void ImplicitSuperTwisting::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  assert(s.period_s > 0.0);  // the simulator samples with a positive period
  const double sigma = s.sigma[0], tg = s.period_s * p_.g;
  // The generalized equation σ̃ + a|σ̃|^½ sgn σ̃ + b Sgn(σ̃) ∋ z (header).
  const double z = sigma + tg * m[0];
  const double a = tg * lambda_, b = tg * s.period_s * alpha_;
  double v = 0.0;
  if (std::fabs(z) <= b) {
    v = -sigma / tg;  // σ̃ = 0: w_{k+1} = w_k − z/(T g), and v = w_{k+1}
    m[0] = v;
  } else {
    const double excess = std::fabs(z) - b, sz = sgn(z);
    const double r = 2.0 * excess / (a + std::sqrt(a * a + 4.0 * excess));  // |σ̃|^½, no cancel
    m[0] -= alpha_ * s.period_s * sz;
    v = -lambda_ * r * sz + m[0];
  }
  u[0] = p_.u0 + v;
}

namespace builtin {
void register_super_twisting_implicit(Catalog& c) {
  add_component<ImplicitSuperTwisting>(
      c.controllers,
      "super-twisting, implicit: the backward-Euler step solved exactly (Brogliato et al.)");
}
}  // namespace builtin
}  // namespace vsclab
