#pragma once
/// \file first_order_lag.h
/// First-order lag  τ ẏ + y = K u,  i.e.  ẋ = (K u − x)/τ,  y = x.
/// Transfer function K/(τ s + 1): DC gain K, −3 dB (|G| = K/√2) and −45° at ω = 1/τ,
/// −20 dB/decade above. The paper's pre-filter, eq. (19), is τ = 0.1 s, K = 1.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/filter.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct FirstOrderLagParams {
  double tau_s = 0.1;           ///< time constant τ [s]
  double gain = 1.0;            ///< DC gain K
  double initial_output = 0.0;  ///< y(0) [output unit]
  static const ParamSchema<FirstOrderLagParams>& schema();
};

/// The names of FirstOrderLag's coefficients (coefficients.h), the class's own through its base.
struct FirstOrderLagCoefficientNames {
  enum : std::size_t { kGain, kInvTau, kCoefficients };
};

class FirstOrderLag final : public FusedBlock<FirstOrderLag, Filter>,
                            public LaneCoefficients<FirstOrderLagCoefficientNames> {
 public:
  using Params = FirstOrderLagParams;
  static constexpr const char* kName = "first_order_lag";
  explicit FirstOrderLag(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run for `p` (accepted by coefficients_of), into x0.
  static void initial_state_of(const Params& p, Span x0) { x0[0] = p.initial_output; }
  const Params& params() const { return p_; }
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// y = x, ẋ = (K u − x)/τ (`y` or `dx` null when not wanted).
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    if (y) y[0] = x[0];
    if (dx) dx[0] = (c[kGain] * u[0] - x[0]) * c[kInvTau];
  }

 private:
  Params p_;
};

}  // namespace vsclab
