#include "vsclab/core/analysis/lprs.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "grid_roots.h"
#include "propagator.h"
#include "vsclab/core/analysis/relay_stability.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using detail::Propagator;

/// The symmetric orbit of frequency ω with the command +c on (0, θ) (see lprs.h).
class RelayOrbit {
 public:
  RelayOrbit(const StateSpace& chain, double omega, double c)
      : A_(chain.A), B_(chain.B.col(0)), c_(c), theta_(std::numbers::pi / omega) {
    const Propagator p = Propagator::over(A_, B_, theta_);
    const Eigen::Index n = A_.rows();
    x0_ = -(MatrixXd::Identity(n, n) + p.E).partialPivLu().solve(p.G * c);
  }
  double theta() const { return theta_; }
  /// The state at t ∈ [0, θ].
  VectorXd state(double t) const {
    const Propagator p = Propagator::over(A_, B_, t);
    return p.step(x0_, c_);
  }
  /// The states at t_k = k θ / m, k = 0 … m (one step propagator, applied m times).
  std::vector<VectorXd> waveform(int m) const {
    const Propagator p = Propagator::over(A_, B_, theta_ / m);
    std::vector<VectorXd> xs{x0_};
    for (int k = 0; k < m; ++k) xs.push_back(p.step(xs.back(), c_));
    return xs;
  }

 private:
  MatrixXd A_;
  VectorXd B_;
  double c_, theta_;
  VectorXd x0_;
};

/// σ(t) of the periodic orbit at any t, by the symmetry σ(t + θ) = −σ(t) (D = 0).
double sigma_at(const RelayOrbit& orbit, const Eigen::RowVectorXd& C, double t) {
  const double theta = orbit.theta();
  const double k = std::floor(t / theta);
  const double sign = std::fmod(std::fabs(k), 2.0) == 0.0 ? 1.0 : -1.0;
  return sign * C.dot(orbit.state(std::clamp(t - k * theta, 0.0, theta)));
}

/// Whether σ stays below b from the switch to +c (at −τ) until θ − τ, from the waveform of
/// the half-period (σ_k at k θ/m; the other half by symmetry).
bool consistent(const std::vector<double>& sigma, double theta, double tau, double b) {
  const auto m = static_cast<double>(sigma.size() - 1);
  double scale = 0.0;
  for (const double s : sigma) scale = std::max(scale, std::fabs(s));
  const double tol = 1e-6 * scale;
  const int steps = static_cast<int>(sigma.size()) - 3;  // stop short of the condition itself
  for (int j = 1; j < steps; ++j) {
    const double t = -tau + theta * j / m;
    double r = std::fmod(t, 2.0 * theta);
    if (r < 0.0) r += 2.0 * theta;
    const double sign = r < theta ? 1.0 : -1.0;
    const double pos = (r < theta ? r : r - theta) / theta * m;
    const auto i = std::min(static_cast<std::size_t>(pos), sigma.size() - 2);
    const double f = pos - static_cast<double>(i);
    if (sign * ((1.0 - f) * sigma[i] + f * sigma[i + 1]) > b + tol) return false;
  }
  return true;
}

double max_abs(const std::vector<VectorXd>& xs, const Eigen::RowVectorXd& C, double d) {
  double m = 0.0;
  for (const VectorXd& x : xs) m = std::max(m, std::fabs(C.dot(x) + d));
  return m;
}

/// The orbit at a root ω of the frequency equation, with whether it is consistent.
RelayOscillation oscillation(const LinearPart& lp, double omega, double c, double tau, double b,
                             int points) {
  const RelayOrbit orbit(lp.to_outputs, omega, c);
  const std::vector<VectorXd> xs = orbit.waveform(points);
  RelayOscillation o;
  o.omega_rad_s = omega;
  o.frequency_hz = omega / (2.0 * std::numbers::pi);
  o.command_amplitude = c;
  std::vector<double> sigma;
  for (const VectorXd& x : xs) sigma.push_back(lp.to_sigma.C.row(0).dot(x));
  for (const double s : sigma) o.sigma_amplitude = std::max(o.sigma_amplitude, std::fabs(s));
  // The plant input depends on the states of the filters and the actuator, the first ones.
  const Eigen::Index na = lp.to_plant_input.A.rows();
  for (const VectorXd& x : xs)
    o.plant_input_amplitude = std::max(
        o.plant_input_amplitude,
        std::fabs(lp.to_plant_input.C.row(0).dot(x.head(na)) + lp.to_plant_input.D(0, 0) * c));
  for (Eigen::Index i = 0; i < lp.to_outputs.C.rows(); ++i)
    o.output_amplitudes.push_back(max_abs(xs, lp.to_outputs.C.row(i), lp.to_outputs.D(i, 0) * c));
  o.switching_consistent = consistent(sigma, orbit.theta(), tau, b);
  if (tau < orbit.theta()) {
    try {
      const RelayOrbitStability st = relay_orbit_stability(lp.to_sigma, omega, c, tau);
      o.spectral_radius = st.spectral_radius;
      o.growth_rate_per_s = st.growth_rate_per_s;
      o.orbitally_stable = st.stable;
    } catch (const ConfigError&) {  // a tangential crossing: no map, the NaNs stay
    }
  }
  return o;
}

}  // namespace

std::complex<double> lprs_point(const StateSpace& ss, double omega, double tau) {
  const Eigen::Index n = ss.A.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const double period = 2.0 * std::numbers::pi / omega, theta = 0.5 * period;
  const Eigen::RowVectorXd C = ss.C.row(0);
  const VectorXd B = ss.B.col(0);
  const Eigen::FullPivLU<MatrixXd> lu(ss.A);
  if (!lu.isInvertible()) {
    const RelayOrbit orbit(ss, omega, 1.0);
    return {std::numeric_limits<double>::quiet_NaN(),
            0.25 * std::numbers::pi * sigma_at(orbit, C, -tau)};
  }
  const MatrixXd Ainv = lu.inverse();
  const MatrixXd Eh = detail::expm(ss.A * theta), Ef = detail::expm(ss.A * period);
  const MatrixXd Ed = detail::expm(ss.A * (theta - tau));
  const double re = -0.5 * C.dot((Ainv + period * (I - Ef).partialPivLu().solve(Ed)) * B);
  const double im = 0.25 * std::numbers::pi *
                    C.dot((I + Eh).partialPivLu().solve((I + Eh - 2.0 * Ed) * (Ainv * B)));
  return {re, im};
}

std::vector<RelayOscillation> lprs_roots(const LinearPart& lp, double c, const LprsOptions& o) {
  const double b = o.hysteresis, tau = o.delay_s.value_or(lp.delay_s);
  if (!(c > 0.0)) throw ConfigError(fmt::format("LPRS: the relay level c = {} must be > 0", c));
  if (!(b >= 0.0) || !(tau >= 0.0))
    throw ConfigError(fmt::format("LPRS: hysteresis = {} and delay_s = {} must be >= 0", b, tau));
  if (o.waveform_points < 16)
    throw ConfigError(fmt::format("LPRS: waveform_points = {} must be >= 16", o.waveform_points));
  if (lp.relative_degree == 0)
    throw ConfigError(
        "LPRS: sigma depends directly on the command (relative degree 0): the "
        "relay would switch through an algebraic loop");
  const Eigen::RowVectorXd C = lp.to_sigma.C.row(0);
  auto condition = [&](double w) {
    const RelayOrbit orbit(lp.to_sigma, w, c);
    return sigma_at(orbit, C, orbit.theta() - tau) - b;
  };
  std::vector<RelayOscillation> out;
  for (const double w : detail::grid_roots(condition, log_grid(resolved(o.band, lp))))
    out.push_back(oscillation(lp, w, c, tau, b, o.waveform_points));
  return out;
}

std::vector<RelayOscillation> lprs(const LinearPart& lp, double c, const LprsOptions& o) {
  std::vector<RelayOscillation> out = lprs_roots(lp, c, o);
  std::erase_if(out, [](const RelayOscillation& x) { return !x.switching_consistent; });
  return out;
}

}  // namespace vsclab::analysis
