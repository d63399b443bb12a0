#pragma once
/// \file block.h
/// The continuous-time block: the common base of Plant, Actuator and Filter.
///
///   ẋ = f(t, x, u)        derivatives()   x ∈ R^num_states, u ∈ R^num_inputs
///   y = g(t, x, u)        output()        y ∈ R^num_outputs (u only if direct_feedthrough)
///
/// A block is immutable after construction and every evaluation is `const`: the state lives in
/// the simulator's stacked state vector and is handed in as a span. Public methods are
/// non-virtual; sizes are checked by the simulator once at setup and asserted here. Authors
/// override the private `do_*` hooks, or write one fused `calc()` and derive from FusedBlock
/// (fused_block.h), which implements the hooks through it.
///
/// The simulator evaluates every block at every stage of every step through `evaluate()`, one
/// virtual call that gives the output and the derivatives together. Its default calls
/// do_output() then do_derivatives(); a final class that overrides it (FusedBlock does) has its
/// own code inlined there, so a stage costs one indirect call per block.

#include <cassert>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vsclab/core/lanes.h"
#include "vsclab/core/span.h"

namespace vsclab {

/// A block's Jacobians at a point, each column-major: A = ∂f/∂x (num_states × num_states),
/// B = ∂f/∂u (num_states × num_inputs), C = ∂g/∂x (num_outputs × num_states) and
/// D = ∂g/∂u (num_outputs × num_inputs).
struct BlockJacobians {
  Span A, B, C, D;
};

class ContinuousBlock {
 public:
  ContinuousBlock(const ContinuousBlock&) = delete;
  ContinuousBlock& operator=(const ContinuousBlock&) = delete;
  virtual ~ContinuousBlock();

  /// The registered type name ("mass_spring_damper", "first_order_lag", ...), used in messages.
  const std::string& type_name() const { return type_name_; }
  int num_states() const { return num_states_; }
  int num_inputs() const { return num_inputs_; }
  int num_outputs() const { return num_outputs_; }
  /// True when the output depends on the input (e.g. an ideal gain, a biproper transfer function).
  bool direct_feedthrough() const { return feedthrough_; }

  void derivatives(double t, ConstSpan x, ConstSpan u, Span dx) const {
    assert(static_cast<int>(x.size()) == num_states_ && static_cast<int>(dx.size()) == num_states_);
    assert(static_cast<int>(u.size()) == num_inputs_);
    do_derivatives(t, x, u, dx);
  }
  void output(double t, ConstSpan x, ConstSpan u, Span y) const {
    assert(static_cast<int>(x.size()) == num_states_ && static_cast<int>(y.size()) == num_outputs_);
    assert(static_cast<int>(u.size()) == num_inputs_);
    do_output(t, x, u, y);
  }
  /// y = g(t, x, u) if `y` is not null, then ẋ = f(t, x, u) if `dx` is not null, in one call.
  /// x, u, y and dx address num_states(), num_inputs(), num_outputs() and num_states() values
  /// (the caller checks the sizes once, as the simulator does at setup). The same values as
  /// output() and derivatives(), to the bit.
  void evaluate(double t, const double* x, const double* u, double* y, double* dx) const {
    do_evaluate(t, x, u, y, dx);
  }
  /// The evaluation of `lanes` — W blocks of this one's type, this one among them — side by
  /// side for the ensemble path (lanes.h), or null when the type has no lane path for `arch` or
  /// the lanes cannot share one (a choice parameter that differs). Default: null.
  std::unique_ptr<const LaneBlock> make_lanes(std::span<const ContinuousBlock* const> lanes,
                                              LaneArch arch) const {
    return do_make_lanes(lanes, arch);
  }
  /// Whether this block and `other`, a block of the same type, can share a lane pass: false
  /// when they differ in a choice that the lane evaluation cannot vary per lane (the
  /// pantograph's contact model). Ensemble::compatible() asks it, so that such cases are not
  /// grouped. Default: true.
  bool lanes_compatible_with(const ContinuousBlock& other) const {
    return do_lanes_compatible(other);
  }
  /// The exact Jacobians at (t, x, u) into `out` (spans of the sizes BlockJacobians gives), when
  /// the block has them: a FusedBlock with calc_t<T> differentiates its evaluation on dual
  /// numbers (dual.h). False, and `out` untouched, for a block without them: linearize() then
  /// takes central differences.
  bool jacobians(double t, ConstSpan x, ConstSpan u, const BlockJacobians& out) const {
    assert(static_cast<int>(x.size()) == num_states_ && static_cast<int>(u.size()) == num_inputs_);
    assert(out.A.size() == static_cast<std::size_t>(num_states_ * num_states_) &&
           out.B.size() == static_cast<std::size_t>(num_states_ * num_inputs_) &&
           out.C.size() == static_cast<std::size_t>(num_outputs_ * num_states_) &&
           out.D.size() == static_cast<std::size_t>(num_outputs_ * num_inputs_));
    return do_jacobians(t, x, u, out);
  }
  /// The state at the start of a run; may depend on parameters (e.g. a static equilibrium).
  void initial_state(Span x0) const {
    assert(static_cast<int>(x0.size()) == num_states_);
    do_initial_state(x0);
  }
  /// Names of the states, for recording (default "x0", "x1", ...).
  virtual std::vector<std::string> state_names() const;
  /// Extra named signals a block can report on request (a plant's speed, its parameters...).
  virtual std::vector<std::string> aux_names() const { return {}; }
  void aux(double t, ConstSpan x, ConstSpan u, Span out) const { do_aux(t, x, u, out); }

 protected:
  ContinuousBlock(std::string type_name, int num_states, int num_inputs, int num_outputs,
                  bool direct_feedthrough);

 private:
  virtual void do_derivatives(double t, ConstSpan x, ConstSpan u, Span dx) const = 0;
  virtual void do_output(double t, ConstSpan x, ConstSpan u, Span y) const = 0;
  /// Default: do_output() if `y` is not null, then do_derivatives() if `dx` is not null.
  virtual void do_evaluate(double t, const double* x, const double* u, double* y, double* dx) const;
  virtual void do_initial_state(Span x0) const;  ///< default: zeros
  virtual std::unique_ptr<const LaneBlock> do_make_lanes(std::span<const ContinuousBlock* const>,
                                                         LaneArch) const {
    return nullptr;
  }
  virtual void do_aux(double, ConstSpan, ConstSpan, Span) const {}
  virtual bool do_jacobians(double, ConstSpan, ConstSpan, const BlockJacobians&) const {
    return false;
  }
  virtual bool do_lanes_compatible(const ContinuousBlock&) const { return true; }

  std::string type_name_;
  int num_states_, num_inputs_, num_outputs_;
  bool feedthrough_;
};

}  // namespace vsclab
