#include "vsclab/controllers/hgo_vsc.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<HgoVscParams>& HgoVscParams::schema() {
  using P = HgoVscParams;
  constexpr auto kMax = std::numeric_limits<std::size_t>::max();
  static const auto s =
      ParamSchema<P>(HgoVsc::kName)
          .integer("order", &P::order, "-", Range::closed(1, 6),
                   "observer order rho (relative degree)")
          .real("epsilon_s", &P::epsilon_s, "s", Range::positive(),
                "high-gain observer parameter epsilon")
          .reals("observer_alphas", &P::observer_alphas, "", Range::positive(), 0, 6,
                 "alpha_1..alpha_rho of a Hurwitz polynomial; empty: binomial (all poles at "
                 "-1/epsilon)")
          .reals("sliding_poles", &P::sliding_poles, "rad/s",
                 {-std::numeric_limits<double>::infinity(), 0.0, false, true}, 0, 5,
                 "the rho-1 poles of the sliding surface, each < 0")
          .real("K", &P::K, "command unit", Range::positive(), "switching gain")
          .real("mu", &P::mu, "output unit/s^(rho-1)", Range::non_negative(),
                "boundary layer of sigma; 0: sgn")
          .real("u0", &P::u0, "command unit", Range::any(), "constant command offset")
          .reals("estimate_bounds", &P::estimate_bounds, "output unit/s^(i-1)",
                 Range::positive().with_infinite(), 0, kMax,
                 "clip estimate i to +-bound in sigma (peaking protection); empty: none");
  return s;
}

namespace {
const HgoVscParams& validated(const HgoVscParams& p) {  // before the base class uses p.order
  HgoVscParams::schema().validate(p);
  return p;
}
}  // namespace

HgoVsc::Coefficients<double> HgoVsc::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  const auto rho = static_cast<std::size_t>(p.order);
  auto size_rule = [&](const char* key, const std::vector<double>& v, std::size_t n,
                       bool empty_ok) {
    if (v.size() != n && !(empty_ok && v.empty()))
      throw ParamError(kName, key, to_string(v),
                       fmt::format("must have {} entries for order = {}{}", n, rho,
                                   empty_ok ? " (or be empty)" : ""));
  };
  size_rule("observer_alphas", p.observer_alphas, rho, true);
  size_rule("sliding_poles", p.sliding_poles, rho - 1, false);
  size_rule("estimate_bounds", p.estimate_bounds, rho, true);
  // Observer gains α_i / ε^i.
  std::vector<double> alpha = p.observer_alphas;
  if (alpha.empty()) {  // binomial: (s + 1)^ρ
    double b = 1.0;
    for (std::size_t i = 1; i <= rho; ++i)
      alpha.push_back(b = b * static_cast<double>(rho - i + 1) / static_cast<double>(i));
  }
  std::vector<double> l;
  for (std::size_t i = 0; i < rho; ++i)
    l.push_back(alpha[i] / std::pow(p.epsilon_s, static_cast<double>(i + 1)));
  // Π (s − p_j) = s^(ρ−1) + c_{ρ−1} s^(ρ−2) + … + c_1: poly[k] is the coefficient of s^k.
  std::vector<double> poly{1.0};
  for (double pole : p.sliding_poles) {
    std::vector<double> next(poly.size() + 1, 0.0);
    for (std::size_t k = 0; k < poly.size(); ++k) next[k + 1] += poly[k], next[k] -= pole * poly[k];
    poly = next;
  }
  const std::vector<double> cs(poly.begin(), poly.end() - 1);  // c_1..c_{ρ−1}: s^0..s^(ρ−2)
  const std::vector<double> b =
      p.estimate_bounds.empty() ? std::vector<double>(rho, std::numeric_limits<double>::infinity())
                                : p.estimate_bounds;
  const auto at_or_0 = [](const std::vector<double>& v, std::size_t i) {
    return i < v.size() ? v[i] : 0.0;
  };
  return by_name(at<kL0>(at_or_0(l, 0)), at<kL0 + 1>(at_or_0(l, 1)), at<kL0 + 2>(at_or_0(l, 2)),
                 at<kL0 + 3>(at_or_0(l, 3)), at<kL0 + 4>(at_or_0(l, 4)), at<kL0 + 5>(at_or_0(l, 5)),
                 at<kC0>(at_or_0(cs, 0)), at<kC0 + 1>(at_or_0(cs, 1)), at<kC0 + 2>(at_or_0(cs, 2)),
                 at<kC0 + 3>(at_or_0(cs, 3)), at<kC0 + 4>(at_or_0(cs, 4)), at<kB0>(at_or_0(b, 0)),
                 at<kB0 + 1>(at_or_0(b, 1)), at<kB0 + 2>(at_or_0(b, 2)), at<kB0 + 3>(at_or_0(b, 3)),
                 at<kB0 + 4>(at_or_0(b, 4)), at<kB0 + 5>(at_or_0(b, 5)), at<kMu>(p.mu),
                 at<kU0>(p.u0), at<kK>(p.K), at<kOrder>(static_cast<double>(rho)));
}

HgoVsc::HgoVsc(const Params& p)
    : Controller(kName, 1, 1, 0, static_cast<int>(validated(p).order)), p_(p) {
  set_coefficients(coefficients_of(p_));
  const auto rho = static_cast<std::ptrdiff_t>(p_.order);
  const auto c = coefficients().begin();
  l_.assign(c + kL0, c + kL0 + rho);
  c_.assign(c + kC0, c + kC0 + rho - 1);
}

std::vector<std::string> HgoVsc::state_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < num_states(); ++i) out.push_back(fmt::format("e_hat{}", i + 1));
  return out;
}

void HgoVsc::do_reset(const ControllerSample& first, Span, Span x) const {
  std::fill(x.begin(), x.end(), 0.0);
  x[0] = first.measured[0] - first.reference[0];
}

void HgoVsc::do_sample(const ControllerSample& s, Span, ConstSpan x, Span u) const {
  sample_t<double>(coefficients(), {nullptr, nullptr, s.period_s, nullptr, nullptr, x.data()},
                   nullptr, u.data());
}

void HgoVsc::do_derivatives(double, ConstSpan x, ConstSpan measured, ConstSpan reference, ConstSpan,
                            Span dx) const {
  derivatives_t<double>(coefficients(), {nullptr, nullptr, 0.0, measured.data(), reference.data()},
                        x.data(), dx.data());
}

std::unique_ptr<const LaneController> HgoVsc::do_make_lanes(
    std::span<const Controller* const> lanes, LaneArch arch) const {
  return lane_sample_of<HgoVsc>(lanes, arch);
}

namespace builtin {
void register_hgo_vsc(Catalog& c) {
  add_component<HgoVsc>(c.controllers,
                        "output-feedback VSC on a high-gain observer of order rho (Oh & Khalil)");
}
}  // namespace builtin
}  // namespace vsclab
