#pragma once
/// \file linearize.h
/// Linearisation and frequency response of a continuous block, for analysis and Bode plots.
///
///   δẋ = A δx + B δu,   δy = C δx + D δu   around (t, x, u),
///
/// from the block's exact Jacobians where it has them (a block written as calc_t<T>: automatic
/// differentiation on dual numbers, block.h and dual.h), otherwise by central differences of
/// derivatives() and output() (exact up to rounding for linear blocks); and the SISO frequency
/// response G(jω) = C (jωI − A)⁻¹ B + D.

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "vsclab/core/block.h"

namespace vsclab {

struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
};

/// How linearize() takes the derivatives.
enum class Derivatives {
  Exact,               ///< the block's exact Jacobians when it has them, else central differences
  CentralDifferences,  ///< central differences always (to compare against)
};

/// Linearises `block` around (t, x, u); empty x/u mean zeros. `rel_step` scales the
/// perturbation of the central differences: δ = rel_step · max(1, |value|).
StateSpace linearize(const ContinuousBlock& block, double t = 0.0, std::vector<double> x = {},
                     std::vector<double> u = {}, double rel_step = 1e-6,
                     Derivatives how = Derivatives::Exact);

/// Series connection: the output of `first` drives `second` (SISO or matching sizes).
StateSpace series(const StateSpace& first, const StateSpace& second);

/// G(jω) of input `in` to output `out`.
std::complex<double> frequency_response(const StateSpace& ss, double omega_rad_s, int out = 0,
                                        int in = 0);

}  // namespace vsclab
