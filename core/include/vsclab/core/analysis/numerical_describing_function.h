#pragma once
/// \file numerical_describing_function.h
/// The describing function of a law measured from the law itself: drive its own sample() (with
/// its memory: the 2-VSC's extremum, super-twisting's integral, a first difference) with
///
///   σ_k = a sin(ω t_k),   t_k = k T,   T = 2π / (ω · samples_per_period),
///
/// let it settle for `settle_periods`, and take the first Fourier coefficients of its output
/// over the next `periods` periods (the rectangle rule, exact for the sampled sequence):
///
///   U = (2/K) Σ_k u_k (sin ωt_k + j cos ωt_k),   N = −U / a      (describing_function.h).
///
/// The sampled law differs from its continuous-time idealisation by O(ωT): a memoryless law
/// switches within one sample of the ideal instant, a law with memory acts up to a sample late.

#include <complex>

#include "vsclab/core/controller.h"

namespace vsclab::analysis {

struct NumericalDescribingFunctionOptions {
  int samples_per_period = 20000;
  int settle_periods = 3;
  int periods = 10;
};

/// N(a, ω) of `law` (a law on σ, without continuous states). Throws ConfigError for another
/// law, a ≤ 0, ω ≤ 0 or options below 1 (settle_periods: 0).
std::complex<double> numerical_describing_function(
    const Controller& law, double a, double omega_rad_s,
    const NumericalDescribingFunctionOptions& options = {});

}  // namespace vsclab::analysis
