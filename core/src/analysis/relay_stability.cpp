#include "vsclab/core/analysis/relay_stability.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "propagator.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis {

RelayOrbitStability relay_orbit_stability(const StateSpace& ss, double omega, double c,
                                          double tau) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  const double theta = std::numbers::pi / omega;
  if (!(tau < theta))
    throw ConfigError(fmt::format(
        "relay orbit stability: the delay {} s is not below the half-period {} s", tau, theta));
  const Eigen::Index n = ss.A.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const VectorXd B = ss.B.col(0);
  const Eigen::RowVectorXd C = ss.C.row(0);
  // The orbit's state at the start of the +c half-period (lprs.h), then at θ − τ: the section.
  const detail::Propagator half = detail::Propagator::over(ss.A, B, theta);
  const VectorXd x0 = -(I + half.E).partialPivLu().solve(half.G * c);
  RelayOrbitStability s;
  s.section_state = detail::Propagator::over(ss.A, B, theta - tau).step(x0, c);
  const VectorXd v = ss.A * s.section_state + B * c;  // the field while the command is +c
  const double cv = C.dot(v);
  if (!(std::fabs(cv) > 1e-12 * C.cwiseAbs().dot(v.cwiseAbs())))
    throw ConfigError("relay orbit stability: sigma crosses the section tangentially (C v = 0)");
  s.jacobian = -(I - v * C / cv) * half.E;
  const Eigen::VectorXcd mu = detail::eigenvalues(s.jacobian);
  s.multipliers.assign(mu.begin(), mu.end());
  std::sort(s.multipliers.begin(), s.multipliers.end(),
            [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  s.spectral_radius = s.multipliers.empty() ? 0.0 : std::abs(s.multipliers.front());
  s.growth_rate_per_s = std::log(s.spectral_radius) / theta;
  s.stable = s.spectral_radius < 1.0;
  return s;
}

}  // namespace vsclab::analysis
