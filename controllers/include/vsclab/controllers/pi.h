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

#include "vsclab/core/coefficients.h"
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

/// The names of Pi's coefficients (coefficients.h), the class's own through its base. The
/// anti-windup choice is a coefficient (1: clamping, 0: none), so laws of either choice share
/// lanes.
struct PiCoefficientNames {
  enum : std::size_t { kKp, kKi, kU0, kUmin, kUmax, kClamping, kCoefficients };
};

class Pi final : public Controller, public LaneCoefficients<PiCoefficientNames> {
 public:
  using Params = PiParams;
  static constexpr const char* kName = "pi";
  explicit Pi(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  std::vector<std::string> memory_names() const override { return {"integral"}; }
  /// kp and ki may follow a gain schedule (gain_schedule.h).
  std::vector<SchedulableParameter> schedulable_parameters() const override;

  // The lane path (lanes.h): one sample for one case and for W lanes.
  /// The law above: ε = r − y, u = clamp(u0 + kp ε + I, u_min, u_max) (std::clamp's
  /// comparisons), and I += ki T ε unless clamping holds it (a select); kp and ki scheduled
  /// (in.gains) or the coefficients'.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T* m, T* u) {
    using Ops = lane::Ops<T>;
    const T kp = in.gains ? in.gains[0] : c[kKp];
    const T ki = in.gains ? in.gains[1] : c[kKi];
    const T err = in.reference[0] - in.measured[0];
    const T raw = c[kU0] + kp * err + m[0];
    const T out = lane::clamp(raw, c[kUmin], c[kUmax]);
    const T drive = ki * err;
    // The clamping: held while the command is beyond a limit and ε pushes further into it.
    const lane::Mask<T> clamping = c[kClamping] != 0.0;
    const lane::Mask<T> high = (raw > c[kUmax]) & (drive > 0.0);
    const lane::Mask<T> low = (raw < c[kUmin]) & (drive < 0.0);
    const T integrated = m[0] + ki * in.period_s * err;
    m[0] = Ops::select(clamping & high, m[0], Ops::select(clamping & low, m[0], integrated));
    u[0] = out;
  }

 private:
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample& first, Span memory, Span x) const override;
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  Params p_;
};

}  // namespace vsclab
