#include "vsclab/core/analysis/relay_long_run.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

#include "propagator.h"
#include "vsclab/core/analysis/relay_stability.h"

namespace vsclab::analysis {

namespace {

using detail::Propagator;
using Eigen::VectorXd;

/// The relay loop's half-period from the section (σ rising through b, deciding −c): +c for τ,
/// then −c until σ falls through −b; the state there, mirrored, and the time it took.
class HalfPeriod {
 public:
  HalfPeriod(const StateSpace& ss, double c, double tau, double b, double theta)
      : A_(ss.A),
        B_(ss.B.col(0)),
        C_(ss.C.row(0)),
        c_(c),
        b_(b),
        h_(theta / 64.0),
        delay_(Propagator::over(A_, B_, tau)),
        march_(Propagator::over(A_, B_, h_)),
        tau_(tau) {}

  /// nullopt when σ does not fall through −b within 20 half-periods (it stopped switching).
  std::optional<VectorXd> operator()(const VectorXd& x, double& elapsed) const {
    VectorXd y = delay_.step(x, c_);
    for (int j = 0; j < 64 * 20; ++j) {
      const VectorXd next = march_.step(y, -c_);
      if (C_.dot(y) > -b_ && C_.dot(next) <= -b_) {
        const double s = crossing(y, C_.dot(y) + b_, C_.dot(next) + b_);
        elapsed += tau_ + j * h_ + s;
        return -Propagator::over(A_, B_, s).step(y, -c_);
      }
      y = next;
    }
    return std::nullopt;
  }

 private:
  /// The step s ∈ (0, h] from y where σ + b = 0: the secant, then Newton's method.
  double crossing(const VectorXd& y, double g0, double gh) const {
    double s = h_ * g0 / (g0 - gh);
    for (int it = 0; it < 8; ++it) {
      const VectorXd z = Propagator::over(A_, B_, s).step(y, -c_);
      const double g = C_.dot(z) + b_, dg = C_.dot(A_ * z - B_ * c_);
      if (!(dg < 0.0)) break;
      const double next = std::clamp(s - g / dg, 0.0, h_);
      if (std::fabs(next - s) <= 1e-15 * h_) return next;
      s = next;
    }
    return s;
  }
  Eigen::MatrixXd A_;
  VectorXd B_;
  Eigen::RowVectorXd C_;
  double c_, b_, h_;
  Propagator delay_, march_;
  double tau_;
};

/// The unit eigenvector of the multiplier of largest modulus (its real part, or its imaginary
/// part where that is larger, for a complex pair: a direction of the invariant plane).
VectorXd slowest_direction(const Eigen::MatrixXd& M) {
  const detail::Eigendecomposition es = detail::eigendecomposition(M);
  Eigen::Index i = 0;
  es.values.cwiseAbs().maxCoeff(&i);
  const Eigen::VectorXcd v = es.vectors.col(i);
  const VectorXd d = v.real().norm() >= v.imag().norm() ? VectorXd(v.real()) : VectorXd(v.imag());
  return d / d.norm();
}

}  // namespace

RelayLongRun relay_long_run(const StateSpace& ss, double omega, double c, double tau, double b,
                            double rate, const RelayLongRunOptions& o) {
  const double theta = std::numbers::pi / omega;
  const RelayOrbitStability st = relay_orbit_stability(ss, omega, c, tau);
  const VectorXd& x_star = st.section_state;
  const double scale = x_star.norm();
  const double duration = std::clamp(6.0 / std::fabs(rate), 20.0 * theta, o.max_duration_s);
  const HalfPeriod half(ss, c, tau, b, theta);
  RelayLongRun r;
  VectorXd x = x_star + o.perturbation * scale * slowest_direction(st.jacobian);
  r.initial_deviation = r.final_deviation = r.largest_deviation = (x - x_star).norm() / scale;
  bool switching = true;
  const auto stride = static_cast<std::int64_t>(std::max(1.0, duration / theta / 1000.0));
  r.trace_t_s.push_back(0.0), r.trace_deviation.push_back(r.initial_deviation);
  for (std::int64_t k = 1; r.duration_s < duration; ++k) {
    const std::optional<VectorXd> next = half(x, r.duration_s);
    if (!next) {
      switching = false;
      break;
    }
    x = *next;
    r.final_deviation = (x - x_star).norm() / scale;
    r.largest_deviation = std::max(r.largest_deviation, r.final_deviation);
    if (k % stride == 0 || r.final_deviation > 1.0)
      r.trace_t_s.push_back(r.duration_s), r.trace_deviation.push_back(r.final_deviation);
    if (std::isnan(r.left_after_s) && r.final_deviation > 10.0 * r.initial_deviation)
      r.left_after_s = r.duration_s;
    if (r.final_deviation > 1.0) break;
  }
  r.stays = switching && r.final_deviation < r.initial_deviation;
  return r;
}

}  // namespace vsclab::analysis
