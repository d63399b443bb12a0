#include "vsclab/core/analysis/sampled_shooting.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "propagator.h"
#include "sampled_law.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis {

using Eigen::MatrixXd;
using Eigen::VectorXd;

SampledMap::SampledMap(const LinearPart& lp, const Controller& law, double offset)
    : law_(law),
      offset_(offset),
      T_(lp.sample_period_s),
      n_(lp.to_outputs.A.rows()),
      m_(law.memory_size()),
      C_(lp.to_sigma.C.row(0)) {
  detail::check_sampled_law(lp, law, "shooting");
  const detail::Propagator p =
      detail::Propagator::over(lp.to_outputs.A, lp.to_outputs.B.col(0), T_);
  phi_ = p.E, gamma_ = p.G;
}

double SampledMap::law(double sigma, VectorXd& memory, std::int64_t k) const {
  const double zero = 0.0;
  double u = 0.0;
  const ControllerSample cs{static_cast<double>(k) * T_, T_,
                            ConstSpan(&sigma, 1),        ConstSpan(&zero, 1),
                            ConstSpan(&sigma, 1),        {}};
  law_.sample(cs, Span(memory.data(), static_cast<std::size_t>(m_)), ConstSpan(), Span(&u, 1));
  return u - offset_;
}

VectorXd SampledMap::step(const VectorXd& z, std::int64_t k) const {
  VectorXd next(z.size());
  step(z, k, next);
  return next;
}

void SampledMap::step(const VectorXd& z, std::int64_t k, VectorXd& next) const {
  next.tail(m_) = z.tail(m_);  // the law updates its memory there in place
  const double zero = 0.0, s = sigma(z);
  double u = 0.0;
  const ControllerSample cs{
      static_cast<double>(k) * T_, T_, ConstSpan(&s, 1), ConstSpan(&zero, 1), ConstSpan(&s, 1), {}};
  law_.sample(cs, Span(next.data() + n_, static_cast<std::size_t>(m_)), ConstSpan(), Span(&u, 1));
  next.head(n_).noalias() = phi_ * z.head(n_);
  next.head(n_) += gamma_ * (u - offset_);
}

MatrixXd SampledMap::jacobian(const VectorXd& z, std::int64_t k, const VectorXd& scale) const {
  // The law's derivatives by central differences in σ and in each memory slot; the step is
  // relative (|σ|^½ has the derivative λ/(2√|σ|): a step of 1e-6 |σ| keeps its error ~1e-12).
  const double s = sigma(z);
  const VectorXd m0 = z.tail(m_);
  auto response = [&](double sig, const VectorXd& m) {
    VectorXd mem = m;
    VectorXd out(m_ + 1);
    out[0] = law(sig, mem, k);
    out.tail(m_) = mem;
    return out;
  };
  const double ds = s != 0.0 ? 1e-6 * std::fabs(s) : 1e-300;
  const VectorXd d_sigma = (response(s + ds, m0) - response(s - ds, m0)) / (2.0 * ds);
  MatrixXd d_memory(m_ + 1, m_);
  for (Eigen::Index j = 0; j < m_; ++j) {
    const double dm = 1e-6 * std::max({std::fabs(m0[j]), scale[j], 1e-300});
    VectorXd p = m0, q = m0;
    p[j] += dm, q[j] -= dm;
    d_memory.col(j) = (response(s, p) - response(s, q)) / (2.0 * dm);
  }
  MatrixXd J(size(), size());
  J.topLeftCorner(n_, n_) = phi_ + gamma_ * d_sigma[0] * C_;
  J.topRightCorner(n_, m_) = gamma_ * d_memory.row(0);
  J.bottomLeftCorner(m_, n_) = d_sigma.tail(m_) * C_;
  J.bottomRightCorner(m_, m_) = d_memory.bottomRows(m_);
  return J;
}

VectorXd SampledMap::start(double a) const {
  VectorXd z = VectorXd::Zero(size());
  z.head(n_) = C_.transpose() * (a / C_.squaredNorm());
  const double zero = 0.0;
  const ControllerSample cs{0.0, T_, ConstSpan(&a, 1), ConstSpan(&zero, 1), ConstSpan(&a, 1), {}};
  VectorXd memory = VectorXd::Zero(m_);
  law_.reset(cs, Span(memory.data(), static_cast<std::size_t>(m_)), Span());
  z.tail(m_) = memory;
  return z;
}

namespace {

/// The state after settling and the period read from σ's upward crossings of its mean.
struct Settled {
  VectorXd z;
  std::int64_t k = 0;  ///< z's sample index
  int period = 0, oscillations = 0;
};

std::optional<Settled> settle(const SampledMap& f, double omega, double a,
                              const ShootingOptions& o) {
  const double samples_per_period = 2.0 * std::numbers::pi / (omega * f.sample_period_s());
  if (!(samples_per_period >= 2.0) || !std::isfinite(samples_per_period)) return std::nullopt;
  const std::int64_t window = std::min<std::int64_t>(
      static_cast<std::int64_t>(std::ceil(12.0 * samples_per_period)), o.max_settle_samples);
  const std::int64_t settle = std::min<std::int64_t>(
      static_cast<std::int64_t>(o.settle_periods * samples_per_period), o.max_settle_samples);
  VectorXd z = f.start(a), next(z.size());
  std::int64_t k = 0;
  for (; k < settle; ++k) f.step(z, k, next), z.swap(next);
  const VectorXd window_start = z;  // σ only is kept over the window; z is found again
  std::vector<double> s;
  for (std::int64_t j = 0; j < window; ++j, ++k)
    s.push_back(f.sigma(z)), f.step(z, k, next), z.swap(next);
  double mean = 0.0;
  for (const double v : s) mean += v / static_cast<double>(s.size());
  std::vector<std::int64_t> up;  // the first sample at or above the mean after one below it
  for (std::size_t j = 1; j < s.size(); ++j)
    if (s[j - 1] < mean && s[j] >= mean) up.push_back(static_cast<std::int64_t>(j));
  for (std::size_t q = 1; q <= 4 && q + 1 < up.size(); ++q) {
    const std::int64_t p = up[q] - up[0];
    bool periodic = up.size() >= q + 3;
    for (std::size_t j = 0; periodic && j + q < up.size(); ++j) periodic = up[j + q] - up[j] == p;
    if (!periodic) continue;
    z = window_start;
    for (std::int64_t j = 0; j < up[0]; ++j) f.step(z, settle + j, next), z.swap(next);
    return Settled{z, settle + up[0], static_cast<int>(p), static_cast<int>(q)};
  }
  return std::nullopt;
}

}  // namespace

std::optional<SampledShooting> shoot_sampled_orbit(const LinearPart& lp, const Controller& law,
                                                   double offset, double omega, double a,
                                                   const ShootingOptions& o) {
  const SampledMap f(lp, law, offset);
  const auto settled = settle(f, omega, a, o);
  if (!settled) return std::nullopt;
  const int P = settled->period;
  const std::int64_t k0 = settled->k;
  // The map's samples are indexed from k0 (a law that reads the time sees the same instants).
  VectorXd z = settled->z;
  VectorXd scale = z.tail(f.memory_size()).cwiseAbs();
  VectorXd y = z;
  for (int j = 0; j < P; ++j)
    y = f.step(y, k0 + j), scale = scale.cwiseMax(y.tail(scale.size()).cwiseAbs());
  auto orbit = [&](const VectorXd& z0, MatrixXd* M) {
    VectorXd v = z0;
    if (M) *M = MatrixXd::Identity(v.size(), v.size());
    for (int j = 0; j < P; ++j) {
      if (M) *M = f.jacobian(v, k0 + j, scale) * *M;
      v = f.step(v, k0 + j);
    }
    return v;
  };
  MatrixXd M;
  const MatrixXd I = MatrixXd::Identity(z.size(), z.size());
  bool converged = false;
  for (int it = 0; it <= o.newton_iterations && !converged; ++it) {
    const VectorXd r = orbit(z, &M) - z;
    converged = r.norm() <= 1e-10 * z.norm();
    if (!converged) z -= (M - I).fullPivLu().solve(r);
  }
  if (!converged) return std::nullopt;
  SampledShooting out;
  out.period_samples = P, out.oscillations = settled->oscillations;
  out.frequency_hz = settled->oscillations / (P * f.sample_period_s());
  out.state = z, out.monodromy = M;
  double lo = f.sigma(z), hi = lo;
  y = z;
  for (int j = 0; j < P; ++j)
    y = f.step(y, k0 + j), lo = std::min(lo, f.sigma(y)), hi = std::max(hi, f.sigma(y));
  out.sigma_amplitude = 0.5 * (hi - lo);
  const Eigen::VectorXcd mu = detail::eigenvalues(M);
  out.multipliers.assign(mu.begin(), mu.end());
  std::sort(out.multipliers.begin(), out.multipliers.end(),
            [](auto p, auto q) { return std::abs(p) > std::abs(q); });
  out.spectral_radius = out.multipliers.empty() ? 0.0 : std::abs(out.multipliers.front());
  out.growth_rate_per_s = std::log(out.spectral_radius) / (P * f.sample_period_s());
  out.second_radius = out.multipliers.size() > 1 ? std::abs(out.multipliers[1]) : 0.0;
  const RadiusVerdict v = radius_verdict(out.spectral_radius);
  out.stable = v.stable, out.neutral = v.neutral;
  return out;
}

}  // namespace vsclab::analysis
