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

class HgoVsc final : public Controller {
 public:
  using Params = HgoVscParams;
  static constexpr const char* kName = "hgo_vsc";
  explicit HgoVsc(const Params& p = {});
  const Params& params() const { return p_; }
  /// Observer gains α_i / ε^i, i = 1..ρ.
  const std::vector<double>& observer_gains() const { return l_; }
  /// Sliding coefficients c_1..c_{ρ−1}.
  const std::vector<double>& sliding_coefficients() const { return c_; }
  std::vector<std::string> state_names() const override;

 private:
  void do_reset(const ControllerSample& first, Span memory, Span x) const override;
  void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const override;
  void do_derivatives(double t, ConstSpan x, ConstSpan measured, ConstSpan reference, ConstSpan u,
                      Span dx) const override;
  Params p_;
  std::vector<double> l_, c_, bounds_;
};

}  // namespace vsclab
