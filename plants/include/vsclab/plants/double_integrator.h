#pragma once
/// \file double_integrator.h
/// The double integrator of sliding-mode textbooks (Utkin; Shtessel, Edwards, Fridman and
/// Levant, "Sliding Mode Control and Observation", ch. 1):
///
///   ẋ1 = x2,   ẋ2 = b u,    y = (x1, x2),
///
/// with u the plant input (after the saturation, plus the input disturbance d(t): the matched
/// disturbance, ẋ2 = b u + d for b = 1). Both states are measured, so a linear surface
/// σ = c1 (x1 − r) + (x2 − ṙ) can be formed from the measurement (linear_surface.h).

#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"
#include "vsclab/core/plant.h"

namespace vsclab {

struct DoubleIntegratorParams {
  double gain = 1.0;             ///< input gain b [x2 unit/s per input unit]
  std::vector<double> x0{0, 0};  ///< initial state (x1, x2)
  static const ParamSchema<DoubleIntegratorParams>& schema();
};

/// The names of DoubleIntegrator's coefficients (coefficients.h), the class's own through its base.
struct DoubleIntegratorCoefficientNames {
  enum : std::size_t { kGain, kCoefficients };
};

class DoubleIntegrator final : public FusedBlock<DoubleIntegrator, Plant>,
                               public LaneCoefficients<DoubleIntegratorCoefficientNames> {
 public:
  using Params = DoubleIntegratorParams;
  static constexpr const char* kName = "double_integrator";
  /// The sizes: x = [x1, x2], u, y = [x1, x2] (the lanes evaluate with them known to the compiler).
  static constexpr std::size_t kStates = 2, kInputs = 1, kOutputs = 2;
  explicit DoubleIntegrator(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run for `p` (accepted by coefficients_of), into x0.
  static void initial_state_of(const Params& p, Span x0) { x0[0] = p.x0[0], x0[1] = p.x0[1]; }
  const Params& params() const { return p_; }
  std::vector<std::string> state_names() const override { return {"x1", "x2"}; }
  std::vector<PlantOutput> outputs() const override {
    return {{"x1", "x1 unit", "first state"}, {"x2", "x1 unit/s", "second state, x1'"}};
  }
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// y = (x1, x2), ẋ = (x2, b u) (`y` or `dx` null when not wanted).
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    if (y) y[0] = x[0], y[1] = x[1];
    if (!dx) return;
    dx[0] = x[1];
    dx[1] = c[kGain] * u[0];
  }

 private:
  Params p_;
};

}  // namespace vsclab
