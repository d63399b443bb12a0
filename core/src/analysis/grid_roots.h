#pragma once
/// \file grid_roots.h
/// (internal) The roots of a real function of frequency found on a grid: every sign change
/// between two neighbouring grid points where the function is finite, refined by bisection in
/// log ω. A function returns NaN where it is not defined (or not to be trusted, e.g. a phase
/// near its ±π wrap), so no root is reported across such a point.

#include <cmath>
#include <vector>

namespace vsclab::analysis::detail {

template <class F>
double bisect_log(F&& f, double lo, double hi, double f_lo) {
  for (int it = 0; it < 200 && hi / lo - 1.0 > 1e-14; ++it) {
    const double mid = std::sqrt(lo * hi), f_mid = f(mid);
    if (!std::isfinite(f_mid)) break;
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return std::sqrt(lo * hi);
}

/// The roots of f on `grid` (increasing), in increasing order.
template <class F>
std::vector<double> grid_roots(F&& f, const std::vector<double>& grid) {
  std::vector<double> roots;
  double prev = f(grid.front());
  for (std::size_t i = 1; i < grid.size(); ++i) {
    const double cur = f(grid[i]);
    if (std::isfinite(prev) && std::isfinite(cur)) {
      if (prev == 0.0)
        roots.push_back(grid[i - 1]);
      else if ((prev < 0.0) != (cur < 0.0) && cur != 0.0)
        roots.push_back(bisect_log(f, grid[i - 1], grid[i], prev));
    }
    prev = cur;
  }
  return roots;
}

}  // namespace vsclab::analysis::detail
