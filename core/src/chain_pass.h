#pragma once
/// \file chain_pass.h
/// (internal) The pass along the continuous chain, written once for one case and for W lanes:
///
///   held command ─► filter 1 ─► … ─► filter n ─► actuator ─► saturation ─(+ d_in(t))─► plant
///
/// T is the scalar type of the saturation: double for one case (Chain, chain.h: the blocks are
/// evaluated by ContinuousBlock::evaluate), a SIMD batch of W doubles for W lanes (the ensemble
/// engine, ensemble_engine.h: the blocks are the lane evaluations, LaneBlock::evaluate). Every
/// signal is a lane array (lanes.h: value i of lane l at [i * W + l]); with W = 1 that is the
/// case's own vector, so both paths read and write their buffers through the same offsets.
///
/// What differs between the two paths is given to the pass as two callables: the input
/// disturbance (the case's sources, per lane) and the controller's continuous states' ẋ. A
/// ChainPass is made for one run: its links point into that run's signal buffers.

#include <cstddef>
#include <vector>

#include "vsclab/core/lanes.h"

namespace vsclab::detail {

/// One block of the chain: its state's offset in the stacked lane array (state index × W),
/// what it reads and what it writes.
template <class Block>
struct ChainLink {
  const Block* block = nullptr;
  std::size_t x_off = 0;
  const double* in = nullptr;
  double* out = nullptr;
};

template <class T, class Block>
struct ChainPass {
  static constexpr std::size_t W = lane::width<T>();

  std::vector<ChainLink<Block>> filters;  ///< in chain order; the first reads the held command
  ChainLink<Block> actuator;              ///< reads the last filter's output (or the command)
  const Block* plant = nullptr;
  double* plant_in = nullptr;       ///< the saturated actuator output
  const double* plant_u = nullptr;  ///< what the plant reads: plant_in, or plant_in + d_in(t)
  std::size_t nu = 0;               ///< plant inputs
  T lower{}, upper{};               ///< the saturation's bounds (saturation.h)
  bool disturbed = false;           ///< the loop has an input disturbance
  bool controller_states = false;   ///< the controller has continuous states

  /// The forward chain at (t, x) with the held command: filter outputs, actuator output,
  /// saturation, and disturb(t) (which writes plant_u from plant_in) when the loop has an input
  /// disturbance. With D, each block's ẋ into its slice of dx.
  template <bool D, class Disturb>
  [[gnu::always_inline]] void forward(double t, const double* x, double* dx,
                                      Disturb&& disturb) const {
    for (const ChainLink<Block>& l : filters) evaluate<D>(l, t, x, dx);
    evaluate<D>(actuator, t, x, dx);
    saturate();
    if (disturbed) disturb(t);
  }

  /// ẋ of the stacked state with the held command and measurement. One pass along the chain:
  /// each block's output and derivative from the same input (the output of the block before
  /// it), one evaluate() call per block, then the plant's, then controller(t, x, dx) for the
  /// controller's states.
  template <class Disturb, class ControllerDx>
  [[gnu::always_inline]] void derivatives(double t, const double* x, double* dx, Disturb&& disturb,
                                          ControllerDx&& controller) const {
    forward<true>(t, x, dx, disturb);
    plant->evaluate(t, x, plant_u, nullptr, dx);
    if (controller_states) controller(t, x, dx);
  }

  /// The plant's output y(t, x) with the plant input of the last pass.
  void plant_output(double t, const double* x, double* y) const {
    plant->evaluate(t, x, plant_u, y, nullptr);
  }

 private:
  template <bool D>
  [[gnu::always_inline]] static void evaluate(const ChainLink<Block>& l, double t, const double* x,
                                              double* dx) {
    if constexpr (D)
      l.block->evaluate(t, x + l.x_off, l.in, l.out, dx + l.x_off);
    else
      l.block->evaluate(t, x + l.x_off, l.in, l.out, nullptr);
  }

  /// The saturation (lane::clamp) of the actuator output into the plant input, one clamp per
  /// channel and lane.
  [[gnu::always_inline]] void saturate() const {
    const double* __restrict in = actuator.out;
    double* __restrict out = plant_in;
    if constexpr (W == 1) {
      if (nu == 1) {
        out[0] = lane::clamp(in[0], lower, upper);
        return;
      }
    }
    for (std::size_t i = 0; i < nu * W; i += W)
      lane::Ops<T>::store(lane::clamp(lane::Ops<T>::load(in + i), lower, upper), out + i);
  }
};

}  // namespace vsclab::detail
