#pragma once
/// \file mass_spring_damper.h
/// Mass–spring–damper driven by a force:
///
///   m ẍ + c ẋ + k x = u + d,     states [x, ẋ] (m, m/s), input u (N), outputs y = (x, ẋ),
///
/// with a constant disturbance force d. Natural frequency ω_n = √(k/m), damping ratio
/// ζ = c / (2√(k m)), static gain 1/k. The framework's second, simple plant. Both states are
/// measured (position in m, velocity in m/s), as for the double integrator, so a linear surface
/// σ = c1 (x − r) + (ẋ − ṙ) can be formed from the measurement (linear_surface.h); the generic
/// metrics track channel 0, the position.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/params.h"
#include "vsclab/core/plant.h"

namespace vsclab {

struct MassSpringDamperParams {
  double mass_kg = 1.0;
  double damping_N_s_per_m = 2.0;
  double stiffness_N_per_m = 100.0;
  double disturbance_N = 0.0;
  double x0_m = 0.0;
  double v0_m_s = 0.0;
  static const ParamSchema<MassSpringDamperParams>& schema();
};

/// The names of MassSpringDamper's coefficients (coefficients.h), the class's own through its base.
struct MassSpringDamperCoefficientNames {
  enum : std::size_t { kDisturbance, kDamping, kStiffness, kMass, kCoefficients };
};

class MassSpringDamper final : public FusedBlock<MassSpringDamper, Plant>,
                               public LaneCoefficients<MassSpringDamperCoefficientNames> {
 public:
  using Params = MassSpringDamperParams;
  static constexpr const char* kName = "mass_spring_damper";
  /// The sizes: x = [x, v], u = F, y = [x, v] (the lanes evaluate with them known to the compiler).
  static constexpr std::size_t kStates = 2, kInputs = 1, kOutputs = 2;
  explicit MassSpringDamper(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  /// Its state at the start of a run for `p` (accepted by coefficients_of), into x0.
  static void initial_state_of(const Params& p, Span x0) {
    x0[0] = p.x0_m;
    x0[1] = p.v0_m_s;
  }
  const Params& params() const { return p_; }
  std::vector<std::string> state_names() const override { return {"x", "v"}; }
  std::vector<PlantOutput> outputs() const override {
    return {{"x", "m", "position of the mass"}, {"v", "m/s", "velocity of the mass x'"}};
  }
  // The lane path (fused_block.h): one evaluation for one case and for W lanes.
  /// y = (x, ẋ), m ẍ = u + d − c ẋ − k x (`y` or `dx` null when not wanted).
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    if (y) y[0] = x[0], y[1] = x[1];
    if (!dx) return;
    dx[0] = x[1];
    dx[1] = (u[0] + c[kDisturbance] - c[kDamping] * x[1] - c[kStiffness] * x[0]) / c[kMass];
  }

 private:
  Params p_;
};

}  // namespace vsclab
