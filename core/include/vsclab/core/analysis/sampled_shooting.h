#pragma once
/// \file sampled_shooting.h
/// The periodic orbit of the sampled loop found by shooting, and its monodromy matrix, for laws
/// other than the relay (docs/chattering.md, section 6, "The monodromy matrix by shooting").
///
/// The sampled loop is a discrete map of z = (x, m), x the linear part's state about the
/// operating point (linear_part.h) and m the law's memory (Controller::memory_size()):
///
///   F(x, m) = (Φ x + Γ (u(σ, m) − u0),  m'(σ, m)),   σ = C x,   Φ = e^{AT},   Γ = ∫₀ᵀ e^{As} ds B,
///
/// u and m' the law's own sample() (σ measured at t_k before the new command acts, as the
/// simulator does). A periodic orbit of P samples is a fixed point of F^P. Its monodromy matrix
/// is the chain rule along the orbit,
///
///   M = ∂F^P/∂z = J_{P−1} ⋯ J_1 J_0,   J_k = [Φ + Γ u_σ C,  Γ u_m;  m'_σ C,  m'_m],
///
/// the law's derivatives u_σ, u_m, m'_σ, m'_m at sample k by central differences of sample().
/// A switching law's sgn has derivative 0 away from σ = 0, so a pattern of switchings that
/// keeps a margin from the samples is locked to them, and the orbit is an isolated fixed point
/// with no phase multiplier. It is stable when every multiplier (eigenvalue of M) is inside the
/// unit circle, ρ(M) < 1; a perturbation along the slowest one grows as ρ^j over j periods, at
/// ln ρ / (P T) per second. A law that integrates a sgn (super-twisting's w' = w − Tα sgn σ)
/// has m'_σ = 0 and m'_m = 1 on a locked pattern: M has the multiplier 1 exactly, and the orbit
/// is neutral to first order (the others decide whether the rest of a perturbation decays).
///
/// The search: from σ = a (the guess's amplitude) and the law reset there, run the map for
/// `settle_periods` periods of the guess ω (at most `max_settle_samples`); take the period P
/// from the upward crossings of σ's mean in the last periods (the smallest number q of
/// consecutive crossing intervals of equal total length, q ≤ 4: P samples hold q oscillations);
/// then Newton's method on F^P(z) − z = 0 with M − I as its Jacobian. Where σ's crossings are
/// not periodic (a law whose map is smooth near the orbit, e.g. a boundary layer in its linear
/// zone, has an invariant circle in place of a locked orbit) or Newton does not converge, there
/// is no result: the shooting finds stable orbits (those the map settles on), and says nothing
/// of unstable ones.

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <optional>
#include <vector>

#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/analysis/radius_verdict.h"
#include "vsclab/core/controller.h"

namespace vsclab::analysis {

struct ShootingOptions {
  int settle_periods = 200;                   ///< periods of the guess run before P is read
  std::int64_t max_settle_samples = 2000000;  ///< at most this many samples settling
  int newton_iterations = 8;                  ///< Newton steps on F^P(z) − z
};

/// A periodic orbit of the sampled loop and its multipliers.
struct SampledShooting {
  int period_samples = 0;        ///< P
  int oscillations = 1;          ///< q: σ's oscillations in P samples
  double frequency_hz = 0.0;     ///< q / (P T)
  double sigma_amplitude = 0.0;  ///< half σ_k's peak-to-peak over the orbit (at the samples)
  Eigen::VectorXd state;         ///< z = (x, m) at the sample after an upward crossing of σ's mean
  Eigen::MatrixXd monodromy;     ///< M = ∂F^P/∂z
  std::vector<std::complex<double>> multipliers;    ///< eigenvalues of M, decreasing |μ|
  static constexpr double kNeutral = kNeutralBand;  ///< |ρ − 1| at most this: neutral
  double spectral_radius = 0.0;                     ///< ρ = max |μ|
  double second_radius = 0.0;                       ///< the second largest |μ|
  double growth_rate_per_s = 0.0;                   ///< ln ρ / (P T) [1/s]
  bool stable = false;                              ///< ρ < 1 − kNeutral
  bool neutral = false;                             ///< |ρ − 1| ≤ kNeutral
};

/// The sampled map F (see the file comment) of `lp` under `law` (a scalar law on σ without
/// continuous states; `offset` its u0): a value type, for the shooting and for its tests.
class SampledMap {
 public:
  SampledMap(const LinearPart& lp, const Controller& law, double offset);
  Eigen::Index size() const { return n_ + m_; }    ///< dim z
  Eigen::Index memory_size() const { return m_; }  ///< the law's memory: the last of z
  double sigma(const Eigen::VectorXd& z) const { return C_.dot(z.head(n_)); }
  /// z_{k+1} = F(z_k); `k` the sample index (its time k T is passed to the law).
  Eigen::VectorXd step(const Eigen::VectorXd& z, std::int64_t k) const;
  /// The same into `next` (of size size(), not z), without allocating.
  void step(const Eigen::VectorXd& z, std::int64_t k, Eigen::VectorXd& next) const;
  /// J_k = ∂F/∂z at z_k; `memory_scale` (size memory_size()) the size of each memory slot over
  /// the orbit, the floor of its difference step (a slot such as super-twisting's w crosses 0).
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& z, std::int64_t k,
                           const Eigen::VectorXd& memory_scale) const;
  /// z with σ = a and the law's memory reset there.
  Eigen::VectorXd start(double a) const;
  double sample_period_s() const { return T_; }

 private:
  /// The law at (σ, m): its command about u0 and its new memory.
  double law(double sigma, Eigen::VectorXd& memory, std::int64_t k) const;
  const Controller& law_;
  double offset_, T_;
  Eigen::Index n_, m_;
  Eigen::MatrixXd phi_;
  Eigen::VectorXd gamma_;
  Eigen::RowVectorXd C_;
};

/// The periodic orbit the sampled loop settles on from the guess (ω, a), with its monodromy;
/// nullopt where σ's crossings are not periodic or Newton's method does not converge. Throws
/// ConfigError for a law that is not scalar, on σ and without continuous states, or a σ of
/// relative degree 0.
std::optional<SampledShooting> shoot_sampled_orbit(const LinearPart& lp, const Controller& law,
                                                   double offset, double omega_guess_rad_s,
                                                   double sigma_amplitude_guess,
                                                   const ShootingOptions& options = {});

}  // namespace vsclab::analysis
