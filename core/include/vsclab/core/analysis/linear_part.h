#pragma once
/// \file linear_part.h
/// The linear part W(s) of a closed loop (closed_loop.h), from the controller's output to the
/// sliding variable σ: the filters, the actuator and the plant linearised at an operating
/// point (linearize.h: each block's exact Jacobians by automatic differentiation, or central
/// differences for a block without calc_t), the surface's row, and the controller's
/// zero-order hold as the delay of half its period:
///
///   W(s) = c_σ G_y(s) e^{−sT/2},   G_y(s) = G_p(s) G_a(s) G_fn(s) … G_f1(s),
///
/// T the controller's sample period (the step when it samples every step), c_σ = ∂σ/∂y the
/// surface's row (the error surface: the unit row of its channel; a linear surface: its c).
/// The hold (1 − e^{−sT})/s of a held command is e^{−sT/2} sin(ωT/2)/(ωT/2) at s = jω: its
/// delay is exactly T/2 and its gain is within 2 % of 1 up to ω = 0.69/T, where a chattering
/// orbit has 9 samples per period; W keeps the delay and drops that gain. (An orbit of a few
/// samples per period is what sampled_orbit.h computes exactly.)
///
/// The operating point: the run's start time t0, every block's initial state (the states the
/// simulator starts from, so the pantograph frozen at s0 starts at its static equilibrium in
/// contact), and as the command the law's offset u0 (its describing function's offset): the
/// value about which a sliding-mode law switches, so the blocks are linearised at the input
/// they see on average during chattering. Each block's input is the previous block's output
/// there; the plant's input is the actuator's output plus the input disturbance at t0. The
/// linearisation of a linear chain does not depend on the point; the point decides whether
/// it exists: refused are a block whose Jacobian is not finite there, a plant that declares the
/// point outside what its linearisation describes (Plant::operating_point_problem, e.g. the
/// pantograph's contact open, λ ≤ 0) and a saturation active there (the actuator's output
/// strictly outside its bounds, where the loop has no input at all).
///
/// The sensor is taken as ideal: its noise and quantization are disturbances, not part of W.

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "vsclab/core/closed_loop.h"
#include "vsclab/core/error.h"
#include "vsclab/core/linearize.h"
#include "vsclab/core/run_settings.h"

namespace vsclab::analysis {

/// One block at the operating point: its state, its input and its output there.
struct BlockPoint {
  std::vector<double> x, u, y;
};

/// Where the loop is linearised (see the file comment).
struct OperatingPoint {
  double t_s = 0.0;      ///< the run's t0 [s]
  double command = 0.0;  ///< the held controller output u_op [command unit]
  std::vector<BlockPoint> filters;
  BlockPoint actuator;
  BlockPoint plant;  ///< u: the applied input (saturated actuator output + d_in(t0))
};

/// Choices that override the default operating point.
struct LinearPartOptions {
  /// u_op; default: the controller's describing-function offset, or 0 without one.
  std::optional<double> command;
  /// The plant's state; default: its initial state (Plant::initial_state).
  std::optional<std::vector<double>> plant_state;
  double rel_step = 1e-6;  ///< central-difference step, relative (linearize.h)
};

/// The linear part of a loop. States of every StateSpace here: [filter 1 … n | actuator |
/// plant] (linearize.h's series order), the first ones shared by all three.
struct LinearPart {
  OperatingPoint point;
  StateSpace to_plant_input;       ///< command → applied plant input (filters, actuator)
  StateSpace to_outputs;           ///< command → plant outputs y
  Eigen::RowVectorXd surface_row;  ///< c_σ = ∂σ/∂y
  StateSpace to_sigma;             ///< command → σ: to_outputs with C = c_σ C_y, D = c_σ D_y
  double sample_period_s = 0.0;    ///< T, the controller's hold
  double delay_s = 0.0;            ///< T/2, the hold's delay in W
  /// Of to_sigma: the smallest r with C A^{r−1} B ≠ 0 (relative_degree()).
  int relative_degree = 0;
  /// The plant input about which a symmetric orbit chatters: that of the equilibrium of the
  /// linearised plant where σ = 0 and ẋ = 0 (least squares: with integrators in the plant, the
  /// smallest change from the point), e.g. −40 N for the pantograph held at λ = 100 N.
  std::vector<double> centre_plant_input;
  /// The mean command about the operating command at the chain's equilibrium where σ = 0
  /// (every block at rest; least squares over the linearised chain, with each block's drift at
  /// the point): 0 when the law's u0 is the static command, and with an integrator in the chain
  /// (its input is 0 in equilibrium). A relay whose command needs a bias chatters
  /// asymmetrically about u0 (unequal half-periods), which the symmetric predictions do not
  /// describe (asymmetric(); docs/chattering.md, section 5).
  double command_bias = 0.0;
  /// How far the actuator's output for centre_plant_input is from the saturation's nearest
  /// bound (infinite without one). An orbit whose plant input swings further about the centre
  /// is clipped on one side: it is not the symmetric orbit that the predictions assume
  /// (reaches_saturation()).
  double saturation_margin = 0.0;

  /// W(jω) = to_sigma(jω) e^{−jω delay_s}.
  std::complex<double> W(double omega_rad_s) const;
  /// y_i(jω)/u(jω) with the hold's delay: plant output `channel` per unit of command.
  std::complex<double> output(double omega_rad_s, int channel) const;
  /// The applied plant input per unit of command, with the hold's delay.
  std::complex<double> plant_input(double omega_rad_s) const;
};

/// The ConfigError of linear_part() for a loop without a linear part at its operating point,
/// with the block concerned, so that a study can report it where that block is configured.
class OperatingPointError : public ConfigError {
 public:
  enum class Block { filter, actuator, saturation, plant, surface };
  OperatingPointError(Block block, int filter_index, const std::string& what)
      : ConfigError(what), block_(block), filter_index_(filter_index) {}
  Block block() const { return block_; }
  int filter_index() const { return filter_index_; }  ///< 0-based, for Block::filter

 private:
  Block block_;
  int filter_index_;
};

/// The linear part of `loop` run with `settings` (see the file comment). Throws
/// OperatingPointError naming the block and the reason when it does not exist at the operating
/// point, ConfigError for a loop without a plant, an actuator or a controller.
LinearPart linear_part(const ClosedLoop& loop, const RunSettings& settings,
                       const LinearPartOptions& options = {});

/// Whether an orbit whose applied plant input swings by `plant_input_amplitude` about the
/// operating point reaches the saturation (amplitude > LinearPart::saturation_margin).
inline bool reaches_saturation(const LinearPart& lp, double plant_input_amplitude) {
  return plant_input_amplitude > lp.saturation_margin;
}

/// Whether a switching law of command amplitude `command_amplitude` (its relay level) chatters
/// asymmetrically: |LinearPart::command_bias| above kAsymmetryRatio of that amplitude. Then the
/// symmetric orbit of the predictions is not the loop's (docs/chattering.md, section 5).
inline constexpr double kAsymmetryRatio = 1e-3;
inline bool asymmetric(const LinearPart& lp, double command_amplitude) {
  return std::abs(lp.command_bias) > kAsymmetryRatio * command_amplitude;
}

/// The relative degree of a SISO state space: 0 if D ≠ 0, else the smallest r ≥ 1 with
/// |C v| > tol Σ_i |C_i| |v_i|, v = A^{r−1} B (the Markov parameter is not a cancellation of its
/// terms to rounding); n + 1 when there is none (the output does not depend on the input).
int relative_degree(const StateSpace& ss, double tol = 1e-8);

/// C A^{r−1} B, the first non-zero Markov parameter (D when r = 0): the input gain of σ's r-th
/// derivative (b1/m2 for the pantograph's λ from the wire force).
double high_frequency_gain(const StateSpace& ss, int r);

}  // namespace vsclab::analysis
