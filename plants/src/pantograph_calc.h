#pragma once
/// \file pantograph_calc.h
/// (internal) The pantograph's evaluation, eqs. (1)–(4), written once for one case (T = double,
/// pantograph.cpp) and for W lanes (a SIMD batch, the units of vsclab_lane_components in
/// plants/CMakeLists.txt). The same operations
/// in the same order as the scalar code always had: lanes give the scalar results to the bit.

#include <cmath>

#include "vsclab/core/lanes.h"
#include "vsclab/plants/pantograph.h"

namespace vsclab {

template <class T>
void Pantograph::calc_t(const Coefficients<T>& c, double t, const T* z, const T* u, T* y, T* dz) {
  using Ops = lane::Ops<T>;
  const T unilateral = c[kUnilateral];
  const T raw = c[kK1] * (z[2] - z[0]) + c[kB1] * (z[3] - z[1]);  // eq. (4)
  const T lambda = Ops::select((unilateral != 0.0) & (raw < 0.0), T(0.0), raw);
  if (y) y[0] = lambda;
  if (!dz) return;
  // The train's position (constant acceleration to v_max over t_ramp, then v_max), and the
  // catenary's parameters there, eq. (1) with cos 2θ = 2 cos²θ − 1.
  T s = c[kS0];
  if (t > 0.0) {
    const T ramp = c[kS0] + 0.5 * c[kAccel] * t * t;
    const T cruise = c[kS0] + 0.5 * c[kVmax] * c[kTramp] + c[kVmax] * (t - c[kTramp]);
    s = Ops::select(T(t) < c[kTramp], ramp, cruise);
  }
  const T c1 = Ops::cos(c[kWave] * s);
  const T c2 = 2.0 * c1 * c1 - 1.0;
  const T m_c = c[kMc0] + c[kMc1] * c1 + c[kMc2] * c2;
  const T b_c = c[kBc0] + c[kBc1] * c1 + c[kBc2] * c2;
  const T k_c = c[kKc0] + c[kKc1] * c1 + c[kKc2] * c2;
  const T fc = u[0];
  const T rel_x = z[2] - z[4], rel_v = z[3] - z[5];
  dz[0] = z[1];
  dz[1] = (lambda - b_c * z[1] - k_c * z[0]) / m_c;  // eq. (2)
  dz[2] = z[3];
  dz[3] = (-c[kB2] * rel_v - c[kK2] * rel_x + fc - lambda) / c[kM2];  // eq. (3)
  dz[4] = z[5];
  dz[5] = (c[kB2] * rel_v + c[kK2] * rel_x - c[kB3] * z[5] - c[kK3] * z[4] + c[kPreload]) /
          c[kM3];  // eq. (3)
}

template <class T>
T Pantograph::speed_t(const Coefficients<T>& c, double t) {
  using Ops = lane::Ops<T>;
  if (t <= 0.0) return Ops::select(c[kTramp] > 0.0, T(0.0), c[kVmax]);
  return Ops::select(T(t) < c[kTramp], c[kAccel] * t, c[kVmax]);
}

template <class T>
void Pantograph::metric_signals_t(const Coefficients<T>& c, double, const T* z, const T* y,
                                  T* out) {
  out[0] = y[0];
  const T raw = c[kK1] * (z[2] - z[0]) + c[kB1] * (z[3] - z[1]);  // eq. (4) before its max
  out[1] = lane::Ops<T>::select(raw <= 0.0, T(1.0), T(0.0));
}

}  // namespace vsclab
