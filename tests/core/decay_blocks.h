#pragma once
// Two test blocks with the same evaluation, ẋ = a u − b x, y = x (test_lanes.cpp): one names and
// stores its coefficients through LaneCoefficients (coefficients.h), the other declares kLanes,
// its enumeration, the Coefficients alias and their storage itself, as a component written
// before LaneCoefficients (or a plug-in) may. Their lane units are written by
// vsclab_lane_components (tests/core/CMakeLists.txt). Their constructors are defined in
// test_lanes.cpp: an inline constructor would make each lane unit, which includes this header,
// emit the blocks' virtual functions and so instantiate the lane path of the other instruction
// set as well, which does not compile there.

#include <array>
#include <cstddef>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"

namespace vsclab::test {

struct DecayCoefficientNames {
  enum : std::size_t { kA, kB, kCoefficients };
};

template <class T, class C>
void decay(const C& c, const T* x, const T* u, T* y, T* dx) {
  if (y) y[0] = x[0];
  if (dx) dx[0] = c[DecayCoefficientNames::kA] * u[0] - c[DecayCoefficientNames::kB] * x[0];
}

class NamedDecay final : public FusedBlock<NamedDecay, Filter>,
                         public LaneCoefficients<DecayCoefficientNames> {
 public:
  NamedDecay(double a, double b);  // out of line (test_lanes.cpp), as a lane block's must be
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    decay(c, x, u, y, dx);
  }
};

class OwnDecay final : public FusedBlock<OwnDecay, Filter> {
 public:
  OwnDecay(double a, double b);
  static constexpr bool kLanes = true;
  template <class T>
  using Coefficients = std::array<T, DecayCoefficientNames::kCoefficients>;
  const Coefficients<double>& coefficients() const { return c_; }
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    decay(c, x, u, y, dx);
  }

 private:
  Coefficients<double> c_;
};

}  // namespace vsclab::test
