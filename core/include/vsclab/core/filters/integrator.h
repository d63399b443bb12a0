#pragma once
/// \file integrator.h
/// Integrator  ẋ = K u,  y = x.  Transfer function K/s.
/// The chattering-avoidance integrator of a second-order sliding-mode scheme: the
/// discontinuous law acts on the derivative of the actuator command (paper, Section II.A).

#include "vsclab/core/coefficients.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct IntegratorParams {
  double gain = 1.0;            ///< K [1/s]
  double initial_output = 0.0;  ///< y(0) [output unit]
  static const ParamSchema<IntegratorParams>& schema();
};

/// The names of Integrator's coefficients (coefficients.h), the class's own through its base.
struct IntegratorCoefficientNames {
  enum : std::size_t { kGain, kCoefficients };
};

class Integrator final : public FusedBlock<Integrator, Filter>,
                         public LaneCoefficients<IntegratorCoefficientNames> {
 public:
  using Params = IntegratorParams;
  static constexpr const char* kName = "integrator";
  explicit Integrator(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run for `p` (accepted by coefficients_of), into x0.
  static void initial_state_of(const Params& p, Span x0) { x0[0] = p.initial_output; }
  const Params& params() const { return p_; }
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// y = x, ẋ = K u (`y` or `dx` null when not wanted).
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    if (y) y[0] = x[0];
    if (dx) dx[0] = c[kGain] * u[0];
  }

 private:
  Params p_;
};

}  // namespace vsclab
