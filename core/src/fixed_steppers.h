#pragma once
/// \file fixed_steppers.h
/// (internal) The fixed-step integration of the stacked state: Boost.Odeint's euler, explicit
/// midpoint (RK2) and runge_kutta4 steppers behind one small interface, so the simulator's loop
/// is compiled once and not once per stepper and state type.
///
/// States of up to kMaxFixedStates entries are stepped as std::array<double, n>: odeint then
/// uses its array_algebra, loops of a compile-time length over a local array (unrolled, no
/// aliasing to assume, no resizing), instead of range_algebra over a heap std::vector. The
/// operations, element by element, are the same: the trajectory is bit-identical. Larger states
/// use std::vector. The 3 × (kMaxFixedStates + 1) instantiations live in fixed_steppers.cpp.

#include <cstddef>
#include <memory>
#include <string>

#include "chain.h"

namespace vsclab::detail {

constexpr std::size_t kMaxFixedStates = 16;

enum class StepperKind { Euler, Midpoint, Rk4 };

/// The kind for a RunSettings::stepper name (validated by its schema).
StepperKind stepper_kind(const std::string& name);

/// One run's stacked state and its stepper. The right-hand side is Chain::derivatives with the
/// run's Workspace (held command and measurement).
class StateStepper {
 public:
  virtual ~StateStepper() = default;
  /// The stacked state (Chain::num_states() values), stepped in place.
  virtual double* state() = 0;
  /// ẋ(t, x) for the next step. This also evaluates the chain (filter outputs, actuator output,
  /// plant input) at (t, x) with the held command: it is the step's first stage, computed
  /// before the metrics and the recording, which read the chain, so it is not done twice.
  virtual void prepare(double t) = 0;
  /// Steps from t to t + h with the ẋ of prepare(t) (odeint's do_step(sys, x, dxdt, t, h), the
  /// same stages as do_step(sys, x, t, h)); returns true when a state is NaN or beyond
  /// `divergence_limit`.
  virtual bool step(double t, double h) = 0;
};

std::unique_ptr<StateStepper> make_state_stepper(StepperKind kind, const Chain& chain, Workspace& w,
                                                 double divergence_limit);

}  // namespace vsclab::detail
