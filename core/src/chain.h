#pragma once
/// \file chain.h
/// (internal) The continuous part of a closed loop as the simulator evaluates it:
///
///   held command ─► filter 1 ─► … ─► filter n ─► actuator ─► saturation ─(+ d_in(t))─► plant
///
/// with the stacked state layout [plant | actuator | filter 1 … n | controller states], the
/// per-run signal buffers (Workspace), the forward chain and the right-hand side of the stacked
/// ODE: the pass of chain_pass.h on one case (the ensemble engine runs the same pass on W
/// lanes). The input disturbance is evaluated at the time of each stage. A Chain is built once
/// per Simulator and is immutable; a Workspace is local to one run.

#include <algorithm>
#include <string>
#include <vector>

#include "chain_pass.h"
#include "vsclab/core/closed_loop.h"
#include "vsclab/core/lanes.h"

namespace vsclab::detail {

/// The signals of one run: the held command and measurement, the reference, the blocks'
/// outputs, the applied plant input and the disturbances, the sliding variable, the controller
/// memory, a recording row and the plant's aux and metric signals. Sized once by
/// Chain::init_workspace(); the chain's pass (`pass`, chain_pass.h) points into its own buffers.
struct Workspace {
  std::vector<double> cmd, ref, y_meas, y_true, y_sensed, fout, act_out, plant_in, memory, row, aux;
  std::vector<double> d_in, d_out, plant_drive, sigma, sigma_true, plant_signals;
  std::vector<double> gains;  ///< the controller's scheduled parameters now (empty: none)
  /// The chain's blocks with their inputs and outputs in these buffers; pass.plant_u is what
  /// the plant reads: plant_in, or plant_drive (+ d_in).
  ChainPass<double, ContinuousBlock> pass;

  Workspace() = default;
  Workspace(const Workspace&) = delete;  // links point into this object's buffers
  Workspace& operator=(const Workspace&) = delete;
};

class Chain {
 public:
  /// The layout of `loop`, whose blocks must outlive the Chain (the Simulator owns both).
  explicit Chain(const ClosedLoop& loop);

  int num_states() const { return n_total_; }
  int actuator_offset() const { return off_a_; }
  int filter_offset(std::size_t i) const { return off_f_[i]; }
  int controller_offset() const { return off_c_; }

  /// Buffers for one run: the constant `reference` on channel 0 (0 on the others, its
  /// derivatives), `row_size` recorded values, `aux_size` aux values, `sigma_size` values of σ
  /// and `plant_signals` metric signals; links resolved.
  void init_workspace(Workspace& w, double reference, std::size_t row_size, std::size_t aux_size,
                      std::size_t sigma_size, std::size_t plant_signals) const;
  bool has_input_disturbance() const { return !d_in_.empty(); }
  /// Every block's initial state into the stacked state x (the controller's is set at its
  /// first sample).
  void initial_state(double* x) const;

  /// The forward chain with the held command: filter outputs, actuator output, saturation,
  /// input disturbance (ChainPass::forward).
  void forward(double t, const double* x, Workspace& w) const {
    w.pass.forward<false>(t, x, nullptr, [this, &w](double ts) { disturb_input(ts, w); });
  }

  /// ẋ of the stacked state with the held command and measurement: one pass along the chain
  /// (ChainPass::derivatives), then the controller's states.
  [[gnu::always_inline]] void derivatives(double t, const double* x, double* dx,
                                          Workspace& w) const {
    w.pass.derivatives(
        t, x, dx, [this, &w](double ts) { disturb_input(ts, w); },
        [this, &w](double ts, const double* xs, double* dxs) {
          controller_->derivatives(ts, ConstSpan(xs + off_c_, nc_), w.y_meas, w.ref, w.cmd,
                                   Span(dxs + off_c_, nc_));
        });
  }

  /// The plant's output y(t, x) with the plant input of `w`.
  void plant_output(double t, const double* x, Workspace& w) const {
    w.pass.plant_output(t, x, w.y_true.data());
  }

  /// plant_drive = plant_in + d_in(t), one source per channel or one for all (closed_loop.h).
  void disturb_input(double t, Workspace& w) const {
    for (int i = 0; i < nu_; ++i) {
      const double d =
          d_in_[d_in_.size() == 1 ? 0 : static_cast<std::size_t>(i)]->evaluate(t).value;
      w.d_in[static_cast<std::size_t>(i)] = d;
      w.plant_drive[static_cast<std::size_t>(i)] = w.plant_in[static_cast<std::size_t>(i)] + d;
    }
  }

  /// "plant (mass_spring_damper) state v" for a stacked-state index.
  std::string describe_state(int i) const;

 private:
  // Raw views of the loop's blocks and their sizes: the per-stage path reads no shared_ptr, no
  // vector of offsets and no virtual size getter.
  const ClosedLoop* loop_;
  const Plant* plant_;
  const Actuator* actuator_;
  const Controller* controller_;
  int np_ = 0, na_ = 0, nc_ = 0, nu_ = 0;  ///< plant, actuator, controller states; plant inputs
  int n_total_ = 0, off_a_ = 0, off_c_ = 0, fout_total_ = 0;
  std::vector<int> off_f_;     ///< filter state offsets
  std::vector<int> fout_off_;  ///< filter output offsets in Workspace::fout
  double sat_lo_ = 0.0, sat_hi_ = 0.0;
  std::vector<const Source*> d_in_;  ///< empty, one for every input, or one per input
};

}  // namespace vsclab::detail
