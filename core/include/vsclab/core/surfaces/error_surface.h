#pragma once
/// \file error_surface.h
/// The error of one channel as the sliding variable, σ = y_m,c − r_c: the default surface of a
/// controller slot (channel 0), which is the classical choice for a plant whose tracked output
/// has relative degree one (or two, for second-order sliding modes) from the command.

#include <cstddef>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/params.h"
#include "vsclab/core/surface.h"

namespace vsclab {

struct ErrorSurfaceParams {
  std::int64_t channel = 0;  ///< the measured channel c
  static const ParamSchema<ErrorSurfaceParams>& schema();
};

/// No coefficients (LaneCoefficientVector, coefficients.h, empty): the channel is a choice,
/// the same in every lane of a pass.
class ErrorSurface final : public Surface, public LaneCoefficientVector {
 public:
  using Params = ErrorSurfaceParams;
  static constexpr const char* kName = "error";
  explicit ErrorSurface(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// σ = y_c − r_c on T (double for one case, a batch for W lanes; lane_batch.h).
  template <class T>
  void sigma_t(const Coefficients<T>&, const T* y, const T* r, T* sigma) const {
    sigma[0] = y[c_] - r[c_];
  }

 private:
  void do_check_channels(int num_measured) const override;
  void do_evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const override {
    sigma_t(coefficients(), measured.data(), reference.data(), sigma.data());
  }
  std::unique_ptr<const LaneSurface> do_make_lanes(std::span<const Surface* const> lanes,
                                                   int num_measured, LaneArch arch) const override;
  Params p_;
  std::size_t c_;
};

}  // namespace vsclab
