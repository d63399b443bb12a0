#pragma once
// Helpers of the tests that measure a map's multipliers by simulation (test_analysis_poincare,
// test_analysis_shooting): an RK4 step of ẋ = A x + B u with u held, the central-difference
// Jacobian of a map, the moduli of its eigenvalues, and those at the map's own fixed point.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace vsclab {

/// One RK4 step of ẋ = A x + B u, u held over h.
inline Eigen::VectorXd rk4_step(const Eigen::MatrixXd& A, const Eigen::VectorXd& B,
                                const Eigen::VectorXd& x, double u, double h) {
  auto f = [&](const Eigen::VectorXd& z) -> Eigen::VectorXd { return A * z + B * u; };
  const Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                        k4 = f(x + h * k3);
  return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

/// Central differences of the map at x, the step of each coordinate relative to its size (the
/// states differ by orders of magnitude: N, m, m/s).
template <typename Map>
Eigen::MatrixXd jacobian(const Map& map, const Eigen::VectorXd& x, double rel) {
  Eigen::MatrixXd J(x.size(), x.size());
  const double floor = 1e-6 * x.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double delta = rel * std::max(std::fabs(x[j]), floor);
    Eigen::VectorXd p = x, m = x;
    p[j] += delta, m[j] -= delta;
    J.col(j) = (map(p) - map(m)) / (2.0 * delta);
  }
  return J;
}

inline std::vector<double> moduli(const Eigen::MatrixXd& J) {
  const Eigen::VectorXcd mu = J.eigenvalues();
  std::vector<double> m;
  for (const auto& z : mu) m.push_back(std::abs(z));
  std::sort(m.rbegin(), m.rend());
  return m;
}

/// The moduli of the multipliers of the simulated map at its own fixed point, found by Newton's
/// method from the predicted section state x.
template <typename Map>
std::vector<double> simulated_moduli(const std::string& name, const Map& map, Eigen::VectorXd x) {
  const double delta = 1e-5;  // relative: the map's rounding (~1e-12) over δ stays ≪ 1e-6
  const auto I = Eigen::MatrixXd::Identity(x.size(), x.size());
  for (int it = 0; it < 4; ++it)  // Newton on P(x) − x = 0 (P − I is invertible off ρ = 1)
    x -= (jacobian(map, x, delta) - I).fullPivLu().solve(map(x) - x);
  EXPECT_LT((map(x) - x).norm(), 1e-9 * x.norm()) << name;
  return moduli(jacobian(map, x, delta));
}

}  // namespace vsclab
