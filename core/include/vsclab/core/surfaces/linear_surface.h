#pragma once
/// \file linear_surface.h
/// A linear sliding surface on the measured channels:
///
///   σ = Σ_i c_i (y_m,i − r_i),    one coefficient per measured channel.
///
/// With the measurement y = (x, ẋ) of a double integrator and a single reference source (whose
/// derivatives give r_1 = ṙ, closed_loop.h), c = [λ, 1] is the textbook surface
/// σ = ė + λ e, e = x − r: on σ = 0 the error decays as e^{−λ t}.

#include <cstddef>
#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/params.h"
#include "vsclab/core/surface.h"

namespace vsclab {

struct LinearSurfaceParams {
  std::vector<double> c{1.0};  ///< coefficients c_i, one per measured channel
  static const ParamSchema<LinearSurfaceParams>& schema();
};

/// Its coefficients (LaneCoefficientVector, coefficients.h) are c, one per measured channel.
class LinearSurface final : public Surface, public LaneCoefficientVector {
 public:
  using Params = LinearSurfaceParams;
  static constexpr const char* kName = "linear";
  explicit LinearSurface(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// σ = Σ c_i (y_i − r_i) on T (double for one case, a batch for W lanes; lane_batch.h).
  template <class T>
  void sigma_t(const Coefficients<T>& c, const T* y, const T* r, T* sigma) const {
    T s(0.0);
    for (std::size_t i = 0; i < c.size(); ++i) s = s + c[i] * (y[i] - r[i]);
    sigma[0] = s;
  }

 private:
  void do_check_channels(int num_measured) const override;
  void do_evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const override {
    sigma_t(coefficients(), measured.data(), reference.data(), sigma.data());
  }
  std::unique_ptr<const LaneSurface> do_make_lanes(std::span<const Surface* const> lanes,
                                                   int num_measured, LaneArch arch) const override;
  Params p_;
};

}  // namespace vsclab
