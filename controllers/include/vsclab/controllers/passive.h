#pragma once
/// \file passive.h
/// A constant command u = u0: the pantograph without control (a fixed wire force), or any
/// open-loop experiment.

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct PassiveParams {
  double u0 = 0.0;  ///< constant command [command unit]
  static const ParamSchema<PassiveParams>& schema();
};

/// The names of Passive's coefficients (coefficients.h), the class's own through its base.
struct PassiveCoefficientNames {
  enum : std::size_t { kU0, kCoefficients };
};

class Passive final : public Controller, public LaneCoefficients<PassiveCoefficientNames> {
 public:
  using Params = PassiveParams;
  static constexpr const char* kName = "passive";
  explicit Passive(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }

  // The lane path (lanes.h): one sample for one case and for W lanes.
  /// u = u0.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>&, T*, T* u) {
    u[0] = c[kU0];
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample&, Span, Span) const override {}
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  Params p_;
};

}  // namespace vsclab
