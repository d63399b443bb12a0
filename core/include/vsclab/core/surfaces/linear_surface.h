#pragma once
/// \file linear_surface.h
/// A linear sliding surface on the measured channels:
///
///   σ = Σ_i c_i (y_m,i − r_i),    one coefficient per measured channel.
///
/// With the measurement y = (x, ẋ) of a double integrator and a single reference source (whose
/// derivatives give r_1 = ṙ, closed_loop.h), c = [λ, 1] is the textbook surface
/// σ = ė + λ e, e = x − r: on σ = 0 the error decays as e^{−λ t}.

#include <vector>

#include "vsclab/core/params.h"
#include "vsclab/core/surface.h"

namespace vsclab {

struct LinearSurfaceParams {
  std::vector<double> c{1.0};  ///< coefficients c_i, one per measured channel
  static const ParamSchema<LinearSurfaceParams>& schema();
};

class LinearSurface final : public Surface {
 public:
  using Params = LinearSurfaceParams;
  static constexpr const char* kName = "linear";
  explicit LinearSurface(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  void do_check_channels(int num_measured) const override;
  void do_evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const override {
    double s = 0.0;
    for (std::size_t i = 0; i < p_.c.size(); ++i) s += p_.c[i] * (measured[i] - reference[i]);
    sigma[0] = s;
  }
  Params p_;
};

}  // namespace vsclab
