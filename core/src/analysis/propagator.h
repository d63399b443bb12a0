#pragma once
/// \file propagator.h
/// (internal) The exact solution of ẋ = A x + B u over a time t with u held constant:
/// x(t) = e^{At} x(0) + Γ(t) u, Γ(t) = ∫₀ᵗ e^{As} ds B, both from one matrix exponential of
/// the block matrix [[A, B], [0, 0]] t (Van Loan), which needs no inverse of A (integrators).

#include <Eigen/Core>

#include "linalg.h"

namespace vsclab::analysis::detail {

struct Propagator {
  Eigen::MatrixXd E;  ///< e^{At}
  Eigen::VectorXd G;  ///< Γ(t)

  static Propagator over(const Eigen::MatrixXd& A, const Eigen::VectorXd& B, double t) {
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
    M.topLeftCorner(n, n) = A * t;
    M.topRightCorner(n, 1) = B * t;
    const Eigen::MatrixXd X = expm(M);
    return {X.topLeftCorner(n, n), X.topRightCorner(n, 1)};
  }
  Eigen::VectorXd step(const Eigen::VectorXd& x, double u) const { return E * x + G * u; }
};

}  // namespace vsclab::analysis::detail
