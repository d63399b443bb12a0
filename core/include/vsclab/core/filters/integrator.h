#pragma once
/// \file integrator.h
/// Integrator  ẋ = K u,  y = x.  Transfer function K/s.
/// The chattering-avoidance integrator of a second-order sliding-mode scheme: the
/// discontinuous law acts on the derivative of the actuator command (paper, Section II.A).

#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct IntegratorParams {
  double gain = 1.0;            ///< K [1/s]
  double initial_output = 0.0;  ///< y(0) [output unit]
  static const ParamSchema<IntegratorParams>& schema();
};

class Integrator final : public FusedBlock<Integrator, Filter> {
 public:
  using Params = IntegratorParams;
  static constexpr const char* kName = "integrator";
  explicit Integrator(const Params& p = {});
  const Params& params() const { return p_; }
  /// y = x, ẋ = K u (fused_block.h: `y` or `dx` is empty when not wanted).
  void calc(double, ConstSpan x, ConstSpan u, Span y, Span dx) const {
    if (!y.empty()) y[0] = x[0];
    if (!dx.empty()) dx[0] = p_.gain * u[0];
  }

 private:
  void do_initial_state(Span x0) const override { x0[0] = p_.initial_output; }
  Params p_;
};

}  // namespace vsclab
