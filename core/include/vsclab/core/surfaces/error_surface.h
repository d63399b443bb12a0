#pragma once
/// \file error_surface.h
/// The error of one channel as the sliding variable, σ = y_m,c − r_c: the default surface of a
/// controller slot (channel 0), which is the classical choice for a plant whose tracked output
/// has relative degree one (or two, for second-order sliding modes) from the command.

#include "vsclab/core/params.h"
#include "vsclab/core/surface.h"

namespace vsclab {

struct ErrorSurfaceParams {
  std::int64_t channel = 0;  ///< the measured channel c
  static const ParamSchema<ErrorSurfaceParams>& schema();
};

class ErrorSurface final : public Surface {
 public:
  using Params = ErrorSurfaceParams;
  static constexpr const char* kName = "error";
  explicit ErrorSurface(const Params& p = {});
  const Params& params() const { return p_; }

 private:
  void do_check_channels(int num_measured) const override;
  void do_evaluate(ConstSpan measured, ConstSpan reference, Span sigma) const override {
    sigma[0] = measured[c_] - reference[c_];
  }
  Params p_;
  std::size_t c_;
};

}  // namespace vsclab
