#pragma once
/// \file sources_test_support.h
/// Helpers of the signal-source tests (test_sources.cpp, test_sources_table_noise.cpp): a
/// source's derivatives against central differences, and the midpoints of an even grid.

#include <gtest/gtest.h>

#include <vector>

#include "vsclab/core/source.h"

namespace vsclab {

/// Central differences of r (against ṙ) and of ṙ (against r̈), as far as the source claims
/// them. With step h the truncation error is h²/6 · max|third derivative| and the rounding
/// error about ε · max|f| / h; each test states the bound it passes as tol1 / tol2.
inline void expect_derivatives(const Source& s, const std::vector<double>& times, double h,
                               double tol1, double tol2) {
  ASSERT_GE(s.derivative_order(), 1);
  for (double t : times) {
    const SourceValue lo = s.evaluate(t - h), mid = s.evaluate(t), hi = s.evaluate(t + h);
    EXPECT_NEAR(mid.d1, (hi.value - lo.value) / (2 * h), tol1) << s.type_name() << " t = " << t;
    if (s.derivative_order() >= 2) {
      EXPECT_NEAR(mid.d2, (hi.d1 - lo.d1) / (2 * h), tol2) << s.type_name() << " t = " << t;
    }
  }
}

/// The midpoints of n equal cells of [from, to].
inline std::vector<double> grid(double from, double to, int n) {
  std::vector<double> ts;
  for (int i = 0; i < n; ++i) ts.push_back(from + (to - from) * (i + 0.5) / n);
  return ts;
}

}  // namespace vsclab
