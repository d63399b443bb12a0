#pragma once
/// \file chain.h
/// (internal) The continuous part of a closed loop as the simulator evaluates it:
///
///   held command ─► filter 1 ─► … ─► filter n ─► actuator ─► saturation ─(+ d_in(t))─► plant
///
/// with the stacked state layout [plant | actuator | filter 1 … n | controller states], the
/// per-run signal buffers (Workspace), the forward chain and the right-hand side of the stacked
/// ODE. The input disturbance is evaluated at the time of each stage. A Chain is built once per
/// Simulator and is immutable; a Workspace is local to one run.

#include <algorithm>
#include <string>
#include <vector>

#include "vsclab/core/closed_loop.h"
#include "vsclab/core/lanes.h"

namespace vsclab::detail {

/// One filter of the chain with its state slice and its input and output signals.
struct Link {
  const Filter* filter;
  int x_off;
  const double* in;
  double* out;
};

/// The signals of one run: the held command and measurement, the reference, the blocks'
/// outputs, the applied plant input and the disturbances, the sliding variable, the controller
/// memory, a recording row and the plant's aux and metric signals. Sized once by
/// Chain::init_workspace(); `links`, `act_in` and `plant_u` point into its own buffers.
struct Workspace {
  std::vector<double> cmd, ref, y_meas, y_true, y_sensed, fout, act_out, plant_in, memory, row, aux;
  std::vector<double> d_in, d_out, plant_drive, sigma, sigma_true, plant_signals;
  std::vector<double> gains;  ///< the controller's scheduled parameters now (empty: none)
  std::vector<Link> links;
  const double* act_in = nullptr;   ///< the actuator's input (cmd or the last filter's output)
  const double* plant_u = nullptr;  ///< what the plant reads: plant_in, or plant_drive (+ d_in)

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
  /// input disturbance.
  void forward(double t, const double* x, Workspace& w) const {
    for (const Link& l : w.links) l.filter->evaluate(t, x + l.x_off, l.in, l.out, nullptr);
    actuator_->evaluate(t, x + off_a_, w.act_in, w.act_out.data(), nullptr);
    saturate(w.act_out.data(), w.plant_in.data());
    if (!d_in_.empty()) disturb_input(t, w);
  }

  /// ẋ of the stacked state with the held command and measurement. One pass along the chain:
  /// each filter's output and derivative from the same input (the output of the block before
  /// it), the actuator's likewise, the saturation, then the plant: one evaluate() call per
  /// block, so the forward chain is not walked twice.
  [[gnu::always_inline]] void derivatives(double t, const double* x, double* dx,
                                          Workspace& w) const {
    for (const Link& l : w.links) l.filter->evaluate(t, x + l.x_off, l.in, l.out, dx + l.x_off);
    actuator_->evaluate(t, x + off_a_, w.act_in, w.act_out.data(), dx + off_a_);
    saturate(w.act_out.data(), w.plant_in.data());
    if (!d_in_.empty()) disturb_input(t, w);
    plant_->evaluate(t, x, w.plant_u, nullptr, dx);
    if (nc_ > 0)
      controller_->derivatives(t, ConstSpan(x + off_c_, nc_), w.y_meas, w.ref, w.cmd,
                               Span(dx + off_c_, nc_));
  }

  /// The plant's output y(t, x) with the plant input of `w`.
  void plant_output(double t, const double* x, Workspace& w) const {
    plant_->evaluate(t, x, w.plant_u, w.y_true.data(), nullptr);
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
  /// The saturation (saturation.h) of the actuator output into the plant input, one clamp per
  /// channel, without the aliasing checks of a general loop.
  void saturate(const double* __restrict in, double* __restrict out) const {
    if (nu_ == 1)
      out[0] = lane::clamp(in[0], sat_lo_, sat_hi_);
    else
      for (int i = 0; i < nu_; ++i) out[i] = lane::clamp(in[i], sat_lo_, sat_hi_);
  }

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
