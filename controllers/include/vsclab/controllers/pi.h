#pragma once
/// \file pi.h
/// PI controller with anti-windup, sampled with period T:
///
///   ε_k = r − y_measured,   u_k = sat( u0 + kp ε_k + I_k ),   I_{k+1} = I_k + ki T ε_k,
///
/// where sat clips to [u_min, u_max] (set these to the downstream saturation in command units).
/// Anti-windup "clamping" (conditional integration): I is not updated while u is saturated and
/// ε pushes further into the saturation. Memory: [I].

#include <limits>
#include <string>

#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct PiParams {
  double kp = 1.0;   ///< proportional gain [command unit / output unit]
  double ki = 10.0;  ///< integral gain [command unit / (output unit s)]
  double u0 = 0.0;   ///< constant offset [command unit]
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();
  std::string anti_windup = "clamping";  ///< clamping | none
  static const ParamSchema<PiParams>& schema();
};

class Pi final : public Controller {
 public:
  using Params = PiParams;
  static constexpr const char* kName = "pi";
  explicit Pi(const Params& p = {});
  const Params& params() const { return p_; }
  std::vector<std::string> memory_names() const override { return {"integral"}; }
  /// kp and ki may follow a gain schedule (gain_schedule.h).
  std::vector<SchedulableParameter> schedulable_parameters() const override;

 private:
  void do_reset(const ControllerSample& first, Span memory, Span x) const override;
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  Params p_;
  bool clamping_;
};

}  // namespace vsclab
