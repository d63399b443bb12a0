#include "vsclab/core/linearize.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "vsclab/core/error.h"

namespace vsclab {

StateSpace linearize(const ContinuousBlock& block, double t, std::vector<double> x,
                     std::vector<double> u, double rel_step, Derivatives how) {
  const int nx = block.num_states(), nu = block.num_inputs(), ny = block.num_outputs();
  if (x.empty()) x.assign(nx, 0.0);
  if (u.empty()) u.assign(nu, 0.0);
  if (static_cast<int>(x.size()) != nx || static_cast<int>(u.size()) != nu)
    throw ConfigError(block.type_name() + ": linearize() got a state or input of the wrong size");
  StateSpace ss{Eigen::MatrixXd::Zero(nx, nx), Eigen::MatrixXd::Zero(nx, nu),
                Eigen::MatrixXd::Zero(ny, nx), Eigen::MatrixXd::Zero(ny, nu)};
  // Eigen's matrices are column-major, the layout of BlockJacobians.
  const auto whole = [](Eigen::MatrixXd& m) {
    return Span(m.data(), static_cast<std::size_t>(m.size()));
  };
  if (how == Derivatives::Exact &&
      block.jacobians(t, x, u, {whole(ss.A), whole(ss.B), whole(ss.C), whole(ss.D)}))
    return ss;
  std::vector<double> dp(nx), dm(nx), yp(ny), ym(ny);
  auto column = [&](std::vector<double>& v, int j, int col, Eigen::MatrixXd& F,
                    Eigen::MatrixXd& G) {
    const double v0 = v[j];
    const double d = rel_step * std::max(1.0, std::fabs(v0));
    v[j] = v0 + d;
    block.derivatives(t, x, u, dp);
    block.output(t, x, u, yp);
    v[j] = v0 - d;
    block.derivatives(t, x, u, dm);
    block.output(t, x, u, ym);
    v[j] = v0;
    for (int i = 0; i < nx; ++i) F(i, col) = (dp[i] - dm[i]) / (2 * d);
    for (int i = 0; i < ny; ++i) G(i, col) = (yp[i] - ym[i]) / (2 * d);
  };
  for (int j = 0; j < nx; ++j) column(x, j, j, ss.A, ss.C);
  for (int j = 0; j < nu; ++j) column(u, j, j, ss.B, ss.D);
  return ss;
}

StateSpace series(const StateSpace& a, const StateSpace& b) {
  if (b.B.cols() != a.C.rows())
    throw ConfigError("series(): output size of the first block != input size of the second");
  const Eigen::Index n1 = a.A.rows(), n2 = b.A.rows();
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(n1 + n2, n1 + n2);
  s.A.topLeftCorner(n1, n1) = a.A;
  s.A.bottomLeftCorner(n2, n1) = b.B * a.C;
  s.A.bottomRightCorner(n2, n2) = b.A;
  s.B = Eigen::MatrixXd::Zero(n1 + n2, a.B.cols());
  s.B.topRows(n1) = a.B;
  s.B.bottomRows(n2) = b.B * a.D;
  s.C = Eigen::MatrixXd::Zero(b.C.rows(), n1 + n2);
  s.C.leftCols(n1) = b.D * a.C;
  s.C.rightCols(n2) = b.C;
  s.D = b.D * a.D;
  return s;
}

std::complex<double> frequency_response(const StateSpace& ss, double omega, int out, int in) {
  const Eigen::Index n = ss.A.rows();
  const std::complex<double> d = ss.D(out, in);
  if (n == 0) return d;
  Eigen::MatrixXcd M = std::complex<double>(0.0, omega) * Eigen::MatrixXcd::Identity(n, n) -
                       ss.A.cast<std::complex<double>>();
  Eigen::VectorXcd b = ss.B.col(in).cast<std::complex<double>>();
  Eigen::VectorXcd xs = M.partialPivLu().solve(b);
  return (ss.C.row(out).cast<std::complex<double>>() * xs)(0) + d;
}

}  // namespace vsclab
