#include "vsclab/core/analysis/asymmetric_relay.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "propagator.h"

namespace vsclab::analysis {

namespace {

using detail::Propagator;
using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The orbit of half-times (θ1, θ2): its start x0 and σ at any t of the period.
class AsymmetricOrbit {
 public:
  AsymmetricOrbit(const StateSpace& ss, double c1, double c2, double t1, double t2)
      : A_(ss.A), B_(ss.B.col(0)), C_(ss.C.row(0)), c1_(c1), c2_(c2), t1_(t1), t2_(t2) {
    const Propagator p1 = Propagator::over(A_, B_, t1), p2 = Propagator::over(A_, B_, t2);
    const MatrixXd M = MatrixXd::Identity(A_.rows(), A_.cols()) - p2.E * p1.E;
    const Eigen::FullPivLU<MatrixXd> lu(M);
    invertible_ = lu.isInvertible();
    if (invertible_) x0_ = lu.solve(p2.E * p1.G * c1 + p2.G * c2);
    x1_ = p1.step(x0_, c1);
  }
  bool invertible() const { return invertible_; }
  /// The state at t of the period (the command c1 on [0, θ1], c2 after).
  VectorXd state(double t) const {
    if (t <= t1_) return Propagator::over(A_, B_, t).step(x0_, c1_);
    return Propagator::over(A_, B_, t - t1_).step(x1_, c2_);
  }
  double sigma(double t) const { return C_.dot(state(t)); }
  /// The period's Poincaré map at the state where σ rises through b (asymmetric_relay.h).
  void stability(double tau, AsymmetricRelayOscillation& out) const {
    const MatrixXd I = MatrixXd::Identity(A_.rows(), A_.cols());
    const VectorXd up = state(t1_ - tau), down = state(t1_ + t2_ - tau);
    auto correction = [&](const VectorXd& f) { return I - f * C_ / C_.dot(f); };
    out.section_state = up;
    out.jacobian = correction(A_ * up + B_ * c1_) * Propagator::over(A_, B_, t1_).E *
                   correction(A_ * down + B_ * c2_) * Propagator::over(A_, B_, t2_).E;
    out.spectral_radius = detail::eigenvalues(out.jacobian).cwiseAbs().maxCoeff();
    out.growth_rate_per_s = std::log(out.spectral_radius) / (t1_ + t2_);
    out.orbitally_stable = out.spectral_radius < 1.0;
  }

 private:
  MatrixXd A_;
  VectorXd B_;
  Eigen::RowVectorXd C_;
  double c1_, c2_, t1_, t2_;
  bool invertible_ = false;
  VectorXd x0_ = VectorXd::Zero(A_.rows()), x1_;
};

/// Newton's method (damped: no half-time changes by more than a quarter of itself in a step,
/// finite-difference Jacobian) on the two switching conditions for the levels c1, c2 from `th`.
std::optional<std::array<double, 2>> solve(const LinearPart& lp, double c1, double c2, double b,
                                           std::array<double, 2> th) {
  const double tau = lp.delay_s;
  auto residual = [&](const std::array<double, 2>& x) -> std::optional<Eigen::Vector2d> {
    if (!(x[0] > tau && x[1] > tau)) return std::nullopt;
    const AsymmetricOrbit o(lp.to_sigma, c1, c2, x[0], x[1]);
    if (!o.invertible()) return std::nullopt;
    return Eigen::Vector2d(o.sigma(x[0] - tau) - b, o.sigma(x[0] + x[1] - tau) + b);
  };
  for (int it = 0; it < 60; ++it) {
    const auto f = residual(th);
    if (!f) return std::nullopt;
    Eigen::Matrix2d J;
    for (std::size_t j = 0; j < 2; ++j) {
      std::array<double, 2> p = th;
      const double h = 1e-7 * th[j];
      p[j] += h;
      const auto fp = residual(p);
      if (!fp) return std::nullopt;
      J.col(static_cast<Eigen::Index>(j)) = (*fp - *f) / h;
    }
    Eigen::Vector2d step = J.fullPivLu().solve(*f);
    step /= std::max({1.0, 4.0 * std::fabs(step[0]) / th[0], 4.0 * std::fabs(step[1]) / th[1]});
    th[0] -= step[0], th[1] -= step[1];
    if ((std::fabs(step[0]) + std::fabs(step[1])) / (th[0] + th[1]) < 1e-13) return th;
  }
  return std::nullopt;
}

}  // namespace

std::optional<AsymmetricRelayOscillation> asymmetric_relay_orbit(const LinearPart& lp, double c,
                                                                 double omega_guess, double b) {
  const double d = lp.command_bias;
  if (!(std::fabs(d) < c)) return std::nullopt;  // the relay cannot hold the centre
  // Continuation in the bias from the symmetric orbit (θ1 = θ2 = π/ω at δ = 0), in ten steps.
  std::optional<std::array<double, 2>> th =
      std::array<double, 2>{std::numbers::pi / omega_guess, std::numbers::pi / omega_guess};
  constexpr int kSteps = 10;
  for (int k = 1; k <= kSteps && th; ++k) {
    const double dk = d * k / kSteps;
    th = solve(lp, c - dk, -c - dk, b, *th);
  }
  if (!th) return std::nullopt;
  const double t1 = (*th)[0], t2 = (*th)[1];
  const AsymmetricOrbit o(lp.to_sigma, c - d, -c - d, t1, t2);
  AsymmetricRelayOscillation out;
  out.high_s = t1, out.low_s = t2;
  out.omega_rad_s = 2.0 * std::numbers::pi / (t1 + t2);
  out.frequency_hz = 1.0 / (t1 + t2);
  constexpr int kPoints = 8192;
  double lo = 0.0, hi = 0.0, sum = 0.0;
  for (int k = 0; k < kPoints; ++k) {
    const double s = o.sigma((t1 + t2) * k / kPoints);
    lo = k ? std::min(lo, s) : s, hi = k ? std::max(hi, s) : s, sum += s;
  }
  out.sigma_amplitude = 0.5 * (hi - lo);
  out.sigma_mean = sum / kPoints;
  o.stability(lp.delay_s, out);
  return out;
}

}  // namespace vsclab::analysis
