#include "vsclab/core/analysis/harmonic_balance.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "grid_roots.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The loop at one (a, ω): F = 1 + W N and the amplitude a* of |W N| = 1.
class Balance {
 public:
  Balance(const LinearPart& lp, const DescribingFunction& df, const HarmonicBalanceOptions& o)
      : lp_(lp), df_(df), o_(o) {}

  std::complex<double> F(double a, double w) const { return 1.0 + lp_.W(w) * df_.N(a, w); }

  /// The a in [a_min, a_max] with |W(jω) N(a, ω)| = 1, or NaN.
  double amplitude(double w) const {
    const double g = std::abs(lp_.W(w));
    auto excess = [&](double a) { return std::log(g * std::abs(df_.N(a, w))); };
    double lo = o_.a_min, hi = o_.a_max;
    if (!(excess(lo) >= 0.0) || !(excess(hi) <= 0.0)) return kNaN;
    for (int it = 0; it < 200 && hi / lo - 1.0 > 1e-15; ++it) {
      const double mid = std::sqrt(lo * hi);
      (excess(mid) > 0.0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
  }

  /// arg(−W N) at (a*(ω), ω): zero at a solution; NaN away from one (|arg| > π/2) so that the
  /// root search does not take the ±π wrap for a root.
  double phase_residual(double w) const {
    const double a = amplitude(w);
    if (!std::isfinite(a)) return kNaN;
    const double r = std::arg(-lp_.W(w) * df_.N(a, w));
    return std::fabs(r) < 0.5 * std::numbers::pi ? r : kNaN;
  }

  /// U_a V_ω − U_ω V_a at (a, ω), times a ω, by central differences.
  double loeb(double a, double w) const {
    const double da = 1e-6 * a, dw = 1e-6 * w;
    const std::complex<double> Fa = (F(a + da, w) - F(a - da, w)) / (2.0 * da);
    const std::complex<double> Fw = (F(a, w + dw) - F(a, w - dw)) / (2.0 * dw);
    return (Fa.real() * Fw.imag() - Fw.real() * Fa.imag()) * a * w;
  }

  Oscillation oscillation(double w) const {
    Oscillation o;
    o.omega_rad_s = w;
    o.frequency_hz = w / (2.0 * std::numbers::pi);
    o.sigma_amplitude = amplitude(w);
    const double u = std::abs(df_.N(o.sigma_amplitude, w)) * o.sigma_amplitude;
    o.command_amplitude = u;
    o.plant_input_amplitude = std::abs(lp_.plant_input(w)) * u;
    for (Eigen::Index i = 0; i < lp_.to_outputs.C.rows(); ++i)
      o.output_amplitudes.push_back(std::abs(lp_.output(w, static_cast<int>(i))) * u);
    o.loeb = loeb(o.sigma_amplitude, w);
    o.stable = o.loeb > 0.0;
    o.filtering = filtering_check(lp_, w);
    return o;
  }

 private:
  const LinearPart& lp_;
  const DescribingFunction& df_;
  const HarmonicBalanceOptions& o_;
};

}  // namespace

FilteringCheck filtering_check(const LinearPart& lp, double w) {
  FilteringCheck c;
  c.ratio = std::abs(lp.W(3.0 * w)) / std::abs(lp.W(w));
  c.passes = c.ratio <= FilteringCheck::kLimit;
  return c;
}

std::vector<Oscillation> harmonic_balance(const LinearPart& lp, const DescribingFunction& df,
                                          const HarmonicBalanceOptions& options) {
  if (!df.N)
    throw ConfigError("harmonic balance: the describing function '" + df.name +
                      "' has no N(a, omega)");
  if (!(options.a_min > 0.0 && options.a_min < options.a_max))
    throw ConfigError(
        fmt::format("harmonic balance: a_min = {} and a_max = {} must satisfy "
                    "0 < a_min < a_max",
                    options.a_min, options.a_max));
  const Balance b(lp, df, options);
  const std::vector<double> grid = log_grid(resolved(options.band, lp));
  std::vector<Oscillation> out;
  for (const double w : detail::grid_roots([&](double w) { return b.phase_residual(w); }, grid))
    out.push_back(b.oscillation(w));
  return out;
}

}  // namespace vsclab::analysis
