#include "fixed_steppers.h"

#include <array>
#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/explicit_generic_rk.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace vsclab::detail {
namespace {

namespace odeint = boost::numeric::odeint;

// Explicit midpoint rule (RK2): k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1), x⁺ = x + h k2.
struct MidpointA1 : boost::array<double, 1> {
  MidpointA1() { (*this)[0] = 0.5; }
};
struct MidpointB : boost::array<double, 2> {
  MidpointB() { (*this)[0] = 0.0, (*this)[1] = 1.0; }
};
struct MidpointC : boost::array<double, 2> {
  MidpointC() { (*this)[0] = 0.0, (*this)[1] = 0.5; }
};
template <class State>
class Midpoint : public odeint::explicit_generic_rk<2, 2, State, double, State, double> {
 public:
  Midpoint()
      : odeint::explicit_generic_rk<2, 2, State, double, State, double>(
            boost::fusion::make_vector(MidpointA1()), MidpointB(), MidpointC()) {}
};
template <class State>
using Euler = odeint::euler<State>;
template <class State>
using Rk4 = odeint::runge_kutta4<State>;

/// odeint's StepperT on the state type State (std::array<double, n> or std::vector<double>).
template <template <class> class StepperT, class State>
class OdeintStepper final : public StateStepper {
 public:
  OdeintStepper(const Chain& chain, Workspace& w, double limit)
      : rhs_{&chain, &w}, limit_(std::min(limit, std::numeric_limits<double>::max())) {
    if constexpr (requires { x_.resize(0); }) {
      x_.assign(chain.num_states(), 0.0);
      dxdt_.assign(chain.num_states(), 0.0);
    }
  }
  double* state() override { return x_.data(); }
  void prepare(double t) override { rhs_(x_, dxdt_, t); }
  bool step(double t, double h) override {
    stepper_.do_step(std::ref(rhs_), x_, dxdt_, t, h);
    // NaN fails the comparison, ±inf exceeds the (finite) limit. A floating-point sum of
    // magnitudes is at least the largest one (and NaN or inf if a state is): when it is within
    // the limit, every state is, and the states are compared one by one only otherwise.
    double sum = 0.0;
    for (const double v : x_) sum += std::fabs(v);
    if (sum <= limit_) return false;
    bool bad = false;
    for (const double v : x_) bad |= !(std::fabs(v) <= limit_);
    return bad;
  }

 private:
  struct Rhs {
    const Chain* chain;
    Workspace* w;
    [[gnu::always_inline]] void operator()(const State& x, State& dx, double t) const {
      chain->derivatives(t, x.data(), dx.data(), *w);
    }
  };
  Rhs rhs_;
  double limit_;
  State x_{}, dxdt_{};
  StepperT<State> stepper_;
};

template <template <class> class StepperT, std::size_t... I>
std::unique_ptr<StateStepper> make_sized(std::index_sequence<I...>, const Chain& chain,
                                         Workspace& w, double limit) {
  using Make = std::unique_ptr<StateStepper> (*)(const Chain&, Workspace&, double);
  static constexpr Make fixed[] = {
      [](const Chain& c, Workspace& ws, double l) -> std::unique_ptr<StateStepper> {
        return std::make_unique<OdeintStepper<StepperT, std::array<double, I + 1>>>(c, ws, l);
      }...};
  const int n = chain.num_states();
  if (n >= 1 && static_cast<std::size_t>(n) <= sizeof...(I)) return fixed[n - 1](chain, w, limit);
  return std::make_unique<OdeintStepper<StepperT, std::vector<double>>>(chain, w, limit);
}

}  // namespace

StepperKind stepper_kind(const std::string& name) {
  if (name == "euler") return StepperKind::Euler;
  if (name == "midpoint") return StepperKind::Midpoint;
  return StepperKind::Rk4;
}

std::unique_ptr<StateStepper> make_state_stepper(StepperKind kind, const Chain& chain, Workspace& w,
                                                 double divergence_limit) {
  using Sizes = std::make_index_sequence<kMaxFixedStates>;
  switch (kind) {
    case StepperKind::Euler:
      return make_sized<Euler>(Sizes{}, chain, w, divergence_limit);
    case StepperKind::Midpoint:
      return make_sized<Midpoint>(Sizes{}, chain, w, divergence_limit);
    case StepperKind::Rk4:
    default:
      return make_sized<Rk4>(Sizes{}, chain, w, divergence_limit);
  }
}

}  // namespace vsclab::detail
