#pragma once
/// \file integrator.h
/// Integrator  ẋ = K u,  y = x.  Transfer function K/s.
/// The chattering-avoidance integrator of a second-order sliding-mode scheme: the
/// discontinuous law acts on the derivative of the actuator command (paper, Section II.A).

#include "vsclab/core/block_kernel.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct IntegratorParams {
  double gain = 1.0;            ///< K [1/s]
  double initial_output = 0.0;  ///< y(0) [output unit]
  static const ParamSchema<IntegratorParams>& schema();
};

class Integrator final : public Filter {
 public:
  using Params = IntegratorParams;
  static constexpr const char* kName = "integrator";
  explicit Integrator(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  VSCLAB_BLOCK_KERNEL_FRIEND(Integrator);
  void do_derivatives(double, ConstSpan, ConstSpan u, Span dx) const override { dx[0] = p_.gain * u[0]; }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = p_.initial_output; }
  Params p_;
};

}  // namespace vsclab
