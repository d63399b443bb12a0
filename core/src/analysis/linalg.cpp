#include "linalg.h"

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

namespace vsclab::analysis::detail {

Eigen::MatrixXd expm(const Eigen::MatrixXd& M) { return M.exp(); }

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& M) { return M.eigenvalues(); }

Eigendecomposition eigendecomposition(const Eigen::MatrixXd& M) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(M);
  return {es.eigenvalues(), es.eigenvectors()};
}

}  // namespace vsclab::analysis::detail
