#pragma once
/// \file implicit_smc_test_support.h
/// Helpers of the implicit sliding-mode tests (test_implicit_smc.cpp, on the textbook loop, and
/// test_implicit_smc_pantograph.cpp): the first-order laws, the observed order of a ladder, and
/// the bounds derived in the header comment of test_implicit_smc.cpp.

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "vsclab/controllers/first_order_smc.h"
#include "vsclab/controllers/implicit_first_order_smc.h"

namespace vsclab {

/// The observed order between two rungs whose steps differ by 2.
inline double order(double coarse, double fine) { return std::log2(coarse / fine); }

inline std::shared_ptr<const Controller> smc1(double K, double u0) {
  return std::make_shared<FirstOrderSmc>(FirstOrderSmcParams{.K = K, .phi = 0.0, .u0 = u0});
}
inline std::shared_ptr<const Controller> smc1_implicit(double K, double g, double u0) {
  return std::make_shared<ImplicitFirstOrderSmc>(
      ImplicitFirstOrderSmcParams{.K = K, .g = g, .u0 = u0});
}

/// The largest |σ_{k+1} − σ_k − T g (f_k − u0)| / (T g) from t_from on: the drift of σ over each
/// sample, in command units (D in the header comment of test_implicit_smc.cpp), from the
/// recorded σ and plant input f.
inline double drift_bound(const std::vector<double>& t, const std::vector<double>& sigma,
                          const std::vector<double>& f, double T, double g, double u0,
                          double t_from) {
  double D = 0.0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    if (t[k] >= t_from - 1e-9)
      D = std::max(D, std::fabs(sigma[k + 1] - sigma[k] - T * g * (f[k] - u0)) / (T * g));
  return D;
}

/// The lower bound of a sampled relay's command_tv_per_s over N samples of period T (the header
/// comment of test_implicit_smc.cpp): with σ > 0 the relay moves σ by −T g k_down, with σ < 0 by
/// +T g k_up, plus a drift ≤ T g D; runs of one sign then last at most R± samples, and every sign
/// change moves u by `jump`.
inline double relay_tv_bound(double k_down, double k_up, double D, double jump, double N,
                             double T) {
  const double r_pos = std::floor((k_up + D) / (k_down - D)) + 1.0;
  const double r_neg = std::floor((k_down + D) / (k_up - D)) + 1.0;
  return jump * (2.0 * N / (r_pos + r_neg) - 2.0) / ((N - 1.0) * T);
}

}  // namespace vsclab
