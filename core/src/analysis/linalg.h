#pragma once
/// \file linalg.h
/// (internal) The analysis' dense kernels that are heavy to instantiate, compiled once in
/// linalg.cpp: Eigen's matrix exponential (unsupported/Eigen/MatrixFunctions: Padé
/// approximation with scaling and squaring) and the eigenvalues of a general real matrix
/// (Eigen::EigenSolver: Hessenberg reduction and the real Schur form). Each unit that called them
/// inline instantiated both templates again (relay_stability.cpp, a 48-line unit, took 14 s at
/// -O3); the results are the same, the same code compiled in one place.

#include <Eigen/Core>

namespace vsclab::analysis::detail {

/// e^M of a square matrix.
Eigen::MatrixXd expm(const Eigen::MatrixXd& M);

/// The eigenvalues of a square real matrix, in EigenSolver's order.
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& M);

/// The eigenvalues and the eigenvectors (columns, in the same order) of a square real matrix.
struct Eigendecomposition {
  Eigen::VectorXcd values;
  Eigen::MatrixXcd vectors;
};
Eigendecomposition eigendecomposition(const Eigen::MatrixXd& M);

}  // namespace vsclab::analysis::detail
