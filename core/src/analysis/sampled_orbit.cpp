#include "vsclab/core/analysis/sampled_orbit.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "propagator.h"
#include "sampled_law.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Pattern = std::vector<double>;  ///< one period of d_k, 2N values

double max_abs(const Pattern& d) {
  double m = 0.0;
  for (const double v : d) m = std::max(m, std::fabs(v));
  return m;
}

/// Whether b is a rotated by `shift` samples, to 1e-9 of their size.
bool same_shifted(const Pattern& a, const Pattern& b, std::size_t shift) {
  const double tol = 1e-9 * std::max(max_abs(a), max_abs(b));
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::fabs(a[(k + shift) % a.size()] - b[k]) > tol) return false;
  return true;
}

bool antisymmetric(const Pattern& d) {
  const std::size_t n = d.size() / 2;
  const double tol = 1e-9 * max_abs(d);
  for (std::size_t k = 0; k < n; ++k)
    if (std::fabs(d[k] + d[k + n]) > tol) return false;
  return true;
}

/// The loop discretised under the hold, and the law run on a periodic σ.
class SampledLoop {
 public:
  SampledLoop(const LinearPart& lp, const Controller& law, double offset,
              const SampledOrbitOptions& o)
      : lp_(lp),
        law_(law),
        offset_(offset),
        o_(o),
        T_(lp.sample_period_s),
        step_(detail::Propagator::over(lp.to_outputs.A, lp.to_outputs.B.col(0), T_)),
        memory_(static_cast<std::size_t>(law.memory_size())) {}

  /// x_0 of the symmetric orbit of the half-period pattern d (Φ^N given).
  VectorXd initial_state(const Pattern& d, const MatrixXd& phi_n) const {
    const std::size_t n = d.size() / 2;
    VectorXd s = VectorXd::Zero(step_.E.rows());
    for (std::size_t j = 0; j < n; ++j) s = step_.step(s, d[j]);
    const auto I = MatrixXd::Identity(s.size(), s.size());
    return -(I + phi_n).partialPivLu().solve(s);
  }

  /// σ_0 … σ_{2N−1} of the orbit.
  Pattern sigma(const Pattern& d, const MatrixXd& phi_n) const {
    const std::size_t n = d.size() / 2;
    Pattern s(d.size());
    VectorXd x = initial_state(d, phi_n);
    for (std::size_t k = 0; k < n; ++k) {
      s[k] = lp_.to_sigma.C.row(0).dot(x);
      s[k + n] = -s[k];
      x = step_.step(x, d[k]);
    }
    return s;
  }

  /// The law's output about its offset, one period after settle_periods on the periodic σ.
  Pattern respond(const Pattern& sigma) {
    const auto p = static_cast<std::int64_t>(sigma.size());
    const std::int64_t first = p * o_.settle_periods;
    double s = 0.0, zero = 0.0, u = 0.0;
    Pattern d(sigma.size());
    for (std::int64_t k = 0; k < first + p; ++k) {
      s = sigma[static_cast<std::size_t>(k % p)];
      const ControllerSample cs{static_cast<double>(k) * T_,
                                T_,
                                ConstSpan(&s, 1),
                                ConstSpan(&zero, 1),
                                ConstSpan(&s, 1),
                                {}};
      if (k == 0) law_.reset(cs, memory_, Span());
      law_.sample(cs, memory_, ConstSpan(), Span(&u, 1));
      if (k >= first) d[static_cast<std::size_t>(k - first)] = u - offset_;
    }
    return d;
  }

  /// The fixed point reached from the response to a sampled sine, if any.
  std::optional<Pattern> search(std::size_t n, const MatrixXd& phi_n) {
    Pattern sine(2 * n);
    for (std::size_t k = 0; k < 2 * n; ++k)
      sine[k] = std::sin(std::numbers::pi * (static_cast<double>(k) + 0.5) / n);
    Pattern d = respond(sine);
    for (int it = 0; it < o_.iterations; ++it) {
      if (max_abs(d) == 0.0 || !antisymmetric(d)) return std::nullopt;
      const Pattern next = respond(sigma(d, phi_n));
      if (same_shifted(next, d, 0)) return d;
      for (std::size_t shift = 1; shift < d.size(); ++shift)
        if (same_shifted(next, d, shift)) return std::nullopt;  // it would only rotate
      d = next;
    }
    return std::nullopt;
  }

  SampledOrbit orbit(const Pattern& d, const MatrixXd& phi_n) const;

 private:
  const LinearPart& lp_;
  const Controller& law_;
  double offset_;
  const SampledOrbitOptions& o_;
  double T_;
  detail::Propagator step_;
  std::vector<double> memory_;
};

SampledOrbit SampledLoop::orbit(const Pattern& d, const MatrixXd& phi_n) const {
  const std::size_t n = d.size() / 2;
  SampledOrbit o;
  o.half_period_samples = static_cast<int>(n);
  o.omega_rad_s = std::numbers::pi / (static_cast<double>(n) * T_);
  o.frequency_hz = o.omega_rad_s / (2.0 * std::numbers::pi);
  o.command = d;
  o.command_amplitude = max_abs(d);
  const auto sub =
      detail::Propagator::over(lp_.to_outputs.A, lp_.to_outputs.B.col(0), T_ / o_.substeps);
  const StateSpace& y = lp_.to_outputs;
  const StateSpace& u = lp_.to_plant_input;
  const Eigen::Index na = u.A.rows();
  o.output_amplitudes.assign(static_cast<std::size_t>(y.C.rows()), 0.0);
  VectorXd x = initial_state(d, phi_n);
  for (std::size_t k = 0; k < n; ++k) {
    o.sigma_sample_amplitude =
        std::max(o.sigma_sample_amplitude, std::fabs(lp_.to_sigma.C.row(0).dot(x)));
    VectorXd xs = x;
    for (int j = 0; j < o_.substeps; ++j) {
      o.sigma_amplitude = std::max(o.sigma_amplitude, std::fabs(lp_.to_sigma.C.row(0).dot(xs)));
      o.plant_input_amplitude = std::max(o.plant_input_amplitude,
                                         std::fabs(u.C.row(0).dot(xs.head(na)) + u.D(0, 0) * d[k]));
      for (Eigen::Index i = 0; i < y.C.rows(); ++i) {
        double& a = o.output_amplitudes[static_cast<std::size_t>(i)];
        a = std::max(a, std::fabs(y.C.row(i).dot(xs) + y.D(i, 0) * d[k]));
      }
      xs = sub.step(xs, d[k]);
    }
    x = step_.step(x, d[k]);
  }
  return o;
}

}  // namespace

std::vector<SampledOrbit> sampled_orbits(const LinearPart& lp, const Controller& law, double offset,
                                         const SampledOrbitOptions& o) {
  detail::check_sampled_law(lp, law, "sampled orbit");
  if (o.max_half_period < 1 || o.iterations < 1 || o.settle_periods < 1 || o.substeps < 1)
    throw ConfigError(
        fmt::format("sampled orbit: max_half_period = {}, iterations = {}, settle_periods = {} and "
                    "substeps = {} must be >= 1",
                    o.max_half_period, o.iterations, o.settle_periods, o.substeps));
  SampledLoop loop(lp, law, offset, o);
  const auto phi =
      detail::Propagator::over(lp.to_outputs.A, lp.to_outputs.B.col(0), lp.sample_period_s).E;
  const double rho = phi.rows() == 0 ? 0.0 : detail::eigenvalues(phi).cwiseAbs().maxCoeff();
  const RadiusVerdict verdict = radius_verdict(rho);
  MatrixXd phi_n = MatrixXd::Identity(phi.rows(), phi.cols());
  std::vector<SampledOrbit> out;
  for (int n = 1; n <= o.max_half_period; ++n) {
    phi_n = phi * phi_n;
    if (const auto d = loop.search(static_cast<std::size_t>(n), phi_n)) {
      out.push_back(loop.orbit(*d, phi_n));
      out.back().spectral_radius = rho;
      out.back().stable = verdict.stable, out.back().neutral = verdict.neutral;
    }
  }
  return out;
}

}  // namespace vsclab::analysis
