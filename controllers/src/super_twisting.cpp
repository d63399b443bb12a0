#include "vsclab/controllers/super_twisting.h"

#include <cmath>
#include <numbers>

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/sign.h"

namespace vsclab {

const ParamSchema<SuperTwistingParams>& SuperTwistingParams::schema() {
  using P = SuperTwistingParams;
  static const auto s =
      with_super_twisting_gains(ParamSchema<P>(SuperTwisting::kName))
          .real("u0", &P::u0, "command unit", Range::any(), "constant command offset");
  return s;
}

SuperTwistingGains super_twisting_gains(double C, double lambda, double alpha) {
  return {lambda > 0.0 ? lambda : 1.5 * std::sqrt(C), alpha > 0.0 ? alpha : 1.1 * C};
}

SuperTwisting::Coefficients<double> SuperTwisting::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  const SuperTwistingGains gains = super_twisting_gains(p.C, p.lambda, p.alpha);
  return by_name(at<kU0>(p.u0), at<kLambda>(gains.lambda), at<kAlpha>(gains.alpha));
}

SuperTwisting::SuperTwisting(const Params& p)
    : Controller(kName, 1, 1, 1, 0, ControllerInput::SlidingVariable), p_(p) {
  set_coefficients(coefficients_of(p_));
}

void SuperTwisting::do_sample(const ControllerSample& s, Span m, ConstSpan, Span u) const {
  sample_t<double>(coefficients(), {s.sigma.data(), nullptr, s.period_s}, m.data(), u.data());
}

std::optional<DescribingFunction> SuperTwisting::do_describing_function() const {
  const double kappa = 2.0 * std::tgamma(1.25) / (std::sqrt(std::numbers::pi) * std::tgamma(1.75));
  const double lambda = coefficients()[kLambda], alpha = coefficients()[kAlpha];
  auto n = [kappa, lambda, alpha](double a, double omega) {
    return std::complex<double>(kappa * lambda / std::sqrt(a),
                                -4.0 * alpha / (std::numbers::pi * a * omega));
  };
  return DescribingFunction{"super-twisting", n, p_.u0, 0.0};
}

std::unique_ptr<const LaneController> SuperTwisting::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<SuperTwisting>(lanes, arch);
}

namespace builtin {
void register_super_twisting(Catalog& c) {
  add_component<SuperTwisting>(
      c.controllers,
      "super-twisting u = u0 - lambda |e|^1/2 sgn e + w, w' = -alpha sgn e (Levant)");
}
}  // namespace builtin
}  // namespace vsclab
