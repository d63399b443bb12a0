#include "vsclab/core/filters/transfer_function.h"

#include <cmath>
#include <limits>
#include <utility>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<TransferFunctionParams>& TransferFunctionParams::schema() {
  constexpr auto kMax = std::numeric_limits<std::size_t>::max();
  static const auto s =
      ParamSchema<TransferFunctionParams>(TransferFunction::kName)
          .reals("numerator", &TransferFunctionParams::numerator, "", Range::any(), 1, kMax,
                 "numerator coefficients b0..bm, descending powers of s")
          .reals("denominator", &TransferFunctionParams::denominator, "", Range::any(), 1, kMax,
                 "denominator coefficients a0..an, descending powers of s, a0 != 0, m <= n");
  return s;
}

namespace {
/// Checks the coefficients before the base class is built from them.
// (Both base-class arguments use it: their evaluation order is unspecified.)
const TransferFunctionParams& validated(const TransferFunctionParams& p) {
  TransferFunctionParams::schema().validate(p);
  return p;
}
}  // namespace

TransferFunction::Coefficients<double> TransferFunction::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  if (p.denominator.front() == 0.0)
    throw ParamError(kName, "denominator", to_string(p.denominator),
                     "must have a non-zero leading coefficient a0");
  if (p.numerator.size() > p.denominator.size())
    throw ParamError(kName, "numerator", to_string(p.numerator),
                     "must not have more coefficients than the denominator (the transfer function "
                     "must be proper)");
  const std::size_t n = p.denominator.size() - 1;
  const double a0 = p.denominator.front();
  std::vector<double> b(n + 1, 0.0);  // padded numerator, normalised by a0
  for (std::size_t i = 0; i < p.numerator.size(); ++i)
    b[n + 1 - p.numerator.size() + i] = p.numerator[i] / a0;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = p.denominator[i + 1] / a0;  // a1..an
  // [b0, a1..an, c_0..c_{n-1}]: state x_i (i = 0..n-1) carries s^i of the canonical realisation;
  // y = Σ (b_{n-i} − a_{n-i} b0) x_i + b0 u.
  std::vector<double> c(2 * n + 1);
  c[0] = b[0];
  for (std::size_t i = 0; i < n; ++i) c[1 + i] = a[i];
  for (std::size_t i = 0; i < n; ++i) c[1 + n + i] = b[n - i] - a[n - 1 - i] * b[0];
  return c;
}

TransferFunction::TransferFunction(const Params& p)
    : Base(kName, static_cast<int>(validated(p).denominator.size() - 1), 1, 1,
           validated(p).numerator.size() == p.denominator.size() && p.numerator.front() != 0.0),
      p_(p) {
  set_coefficients(coefficients_of(p_));
}

double TransferFunction::dc_gain() const {
  // G(s) → (b_i s^kn) / (a_j s^kd) as s → 0, with the lowest-order non-zero coefficients.
  auto lowest = [](const std::vector<double>& c, double& coef) {
    for (std::size_t k = 0; k < c.size(); ++k)
      if (c[c.size() - 1 - k] != 0.0) return coef = c[c.size() - 1 - k], static_cast<int>(k);
    return coef = 0.0, -1;
  };
  double b = 0.0, a = 0.0;
  const int kn = lowest(p_.numerator, b), kd = lowest(p_.denominator, a);
  if (kn < 0) return 0.0;  // zero numerator
  if (kn > kd) return 0.0;
  if (kn == kd) return b / a;
  return std::copysign(std::numeric_limits<double>::infinity(), b / a);  // poles at the origin
}

namespace builtin {
void register_transfer_function(Catalog& c) {
  add_component<TransferFunction>(
      c.filters, "proper transfer function from numerator/denominator coefficients");
}
}  // namespace builtin
}  // namespace vsclab
