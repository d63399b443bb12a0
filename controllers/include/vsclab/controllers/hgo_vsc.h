#pragma once
/// \file hgo_vsc.h
/// Output-feedback VSC with a high-gain observer (Oh & Khalil [19]).
///
/// Observer of order ρ on the measured error e = y_measured − y_ref (held between samples),
/// integrated with the plant by the simulator:
///   ê̇_i = ê_{i+1} + (α_i / ε^i)(e − ê_1),   i = 1 … ρ−1,
///   ê̇_ρ = (α_ρ / ε^ρ)(e − ê_1),
/// with α_i the coefficients of a Hurwitz polynomial s^ρ + α_1 s^(ρ−1) + … + α_ρ (default
/// binomial: every observer pole at −1/ε). ê_i estimates e^(i−1).
///
/// Sliding variable and sampled control:
///   σ̂ = ê_ρ + c_{ρ−1} ê_{ρ−1} + … + c_1 ê_1,   u = u0 − K sat(σ̂ / μ)   (sgn if μ = 0),
/// where s^(ρ−1) + c_{ρ−1} s^(ρ−2) + … + c_1 = Π (s − p_j) for the chosen sliding poles p_j < 0.
/// Peaking protection: each estimate is clipped to ±estimate_bounds[i] in σ̂ (empty: none).
/// ρ is the relative degree from the command to the output: 2 for a force on a mass whose
/// position is measured (the default), 3 for the pantograph with the second-order wire actuator
/// (2 + 1), 1 with an ideal actuator.

#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/params.h"

namespace vsclab {

struct HgoVscParams {
  // Neutral defaults: ρ = 2 (a position-measured mechanical plant, σ̂ = ê_2 + ê_1), a unit
  // gain, no offset. The pantograph's studies state theirs (ρ = 3, poles −60, −60, K = 200 N,
  // u0 = −40 N).
  std::int64_t order = 2;                   ///< ρ
  double epsilon_s = 1e-3;                  ///< ε [s]
  std::vector<double> observer_alphas{};    ///< α_1..α_ρ; empty: binomial
  std::vector<double> sliding_poles{-1.0};  ///< ρ−1 poles [rad/s]
  double K = 1.0;                           ///< [command unit]
  double mu = 0.0;  ///< boundary layer of σ̂ [output unit / s^(ρ−1)]; 0: sgn
  double u0 = 0.0;  ///< [command unit]
  std::vector<double> estimate_bounds{};  ///< ρ bounds (inf allowed); empty: no clipping
  static const ParamSchema<HgoVscParams>& schema();
};

/// The names of HgoVsc's coefficients (coefficients.h), the class's own through its base: the
/// observer gains α_i/ε^i (kL0 + i), the sliding coefficients c_i (kC0 + i), the estimates'
/// bounds (kB0 + i), each for the largest order (6; the entries beyond ρ are 0 and not read),
/// μ, u0, K, and ρ itself (a shape: the lanes of one pass have the same number of states).
struct HgoVscCoefficientNames {
  static constexpr std::size_t kMaxOrder = 6;
  enum : std::size_t {
    kL0,
    kC0 = kL0 + kMaxOrder,
    kB0 = kC0 + kMaxOrder - 1,
    kMu = kB0 + kMaxOrder,
    kU0,
    kK,
    kOrder,
    kCoefficients
  };
};

class HgoVsc final : public Controller, public LaneCoefficients<HgoVscCoefficientNames> {
 public:
  using Params = HgoVscParams;
  static constexpr const char* kName = "hgo_vsc";
  explicit HgoVsc(const Params& p = {});
  /// The coefficients of `p` (coefficients.h), refusing what the constructor refuses.
  static Coefficients<double> coefficients_of(const Params& p);
  const Params& params() const { return p_; }
  /// Observer gains α_i / ε^i, i = 1..ρ.
  const std::vector<double>& observer_gains() const { return l_; }
  /// Sliding coefficients c_1..c_{ρ−1}.
  const std::vector<double>& sliding_coefficients() const { return c_; }
  std::vector<std::string> state_names() const override;

  // The lane path (lanes.h): one sample and one observer for one case and for W lanes.
  /// σ̂ = clip(ê_ρ) + Σ c_i clip(ê_i) (each clip std::clamp's comparisons), u = u0 − K sat(σ̂/μ)
  /// for μ > 0, u0 − K sgn(σ̂) for μ = 0.
  template <class T>
  static void sample_t(const Coefficients<T>& c, const LawSample<T>& in, T*, T* u) {
    using Ops = lane::Ops<T>;
    const std::size_t rho = order_of(c);
    const auto clip = [&](std::size_t i) { return lane::clamp(in.x[i], -c[kB0 + i], c[kB0 + i]); };
    T sigma = clip(rho - 1);
    for (std::size_t i = 0; i + 1 < rho; ++i) sigma += c[kC0 + i] * clip(i);
    const T sat = lane::clamp(sigma / c[kMu], T(-1.0), T(1.0));  // not read where μ = 0
    const T sw = Ops::select(c[kMu] > T(0.0), sat, Ops::sgn(sigma));
    u[0] = c[kU0] - c[kK] * sw;
  }
  /// The observer above: ê̇_i = ê_{i+1} + (α_i/ε^i)(e − ê_1), ê̇_ρ = (α_ρ/ε^ρ)(e − ê_1), with
  /// e = y_measured − y_ref held.
  template <class T>
  static void derivatives_t(const Coefficients<T>& c, const LawSample<T>& in, const T* x, T* dx) {
    const std::size_t rho = order_of(c);
    const T innovation = in.measured[0] - in.reference[0] - x[0];
    for (std::size_t i = 0; i + 1 < rho; ++i) dx[i] = x[i + 1] + c[kL0 + i] * innovation;
    dx[rho - 1] = c[kL0 + rho - 1] * innovation;
  }

 private:
  /// ρ, the same in every lane (lane 0's).
  template <class T>
  static std::size_t order_of(const Coefficients<T>& c) {
    return static_cast<std::size_t>(lane::Ops<T>::get(c[kOrder], 0));
  }
  // Out of line: the lane units, which include this header, instantiate one architecture each.
  std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const> lanes,
                                                      LaneArch arch) const override;
  void do_reset(const ControllerSample& first, Span memory, Span x) const override;
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  void do_derivatives(double t, ConstSpan x, ConstSpan measured, ConstSpan reference, ConstSpan u,
                      Span dx) const override;
  Params p_;
  std::vector<double> l_, c_;  ///< the coefficients' observer gains and sliding coefficients
};

}  // namespace vsclab
