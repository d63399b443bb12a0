#pragma once
/// \file first_order_lag.h
/// First-order lag  τ ẏ + y = K u,  i.e.  ẋ = (K u − x)/τ,  y = x.
/// Transfer function K/(τ s + 1): DC gain K, −3 dB (|G| = K/√2) and −45° at ω = 1/τ,
/// −20 dB/decade above. The paper's pre-filter, eq. (19), is τ = 0.1 s, K = 1.

#include "vsclab/core/block_kernel.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct FirstOrderLagParams {
  double tau_s = 0.1;           ///< time constant τ [s]
  double gain = 1.0;            ///< DC gain K
  double initial_output = 0.0;  ///< y(0) [output unit]
  static const ParamSchema<FirstOrderLagParams>& schema();
};

class FirstOrderLag final : public Filter {
 public:
  using Params = FirstOrderLagParams;
  static constexpr const char* kName = "first_order_lag";
  explicit FirstOrderLag(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  VSCLAB_BLOCK_KERNEL_FRIEND(FirstOrderLag);
  void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override {
    dx[0] = (p_.gain * u[0] - x[0]) * inv_tau_;
  }
  void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = x[0]; }
  void do_initial_state(Span x0) const override { x0[0] = p_.initial_output; }
  Params p_;
  double inv_tau_;
};

}  // namespace vsclab
