#pragma once
/// \file fused_block.h
/// FusedBlock<Derived, Interface>: write a block's evaluation once — the output and the
/// derivatives together — and get the evaluation hooks of ContinuousBlock (do_evaluate,
/// do_output, do_derivatives) from it. Two ways to write it:
///
/// 1. One case: `void calc(double t, ConstSpan x, ConstSpan u, Span y, Span dx) const`, where
///    `y` or `dx` is empty when it is not wanted:
/// \code
///   class Integrator final : public FusedBlock<Integrator, Filter> {
///    public:
///     void calc(double, ConstSpan x, ConstSpan u, Span y, Span dx) const {
///       if (!y.empty()) y[0] = x[0];
///       if (!dx.empty()) dx[0] = p_.gain * u[0];
///     }
///   };
/// \endcode
/// 2. One case or W lanes (the ensemble path, lanes.h): a template on the scalar type T over the
///    block's coefficients — the numbers the evaluation reads, an array with the same layout for
///    one case and for lanes — from the base LaneCoefficients<Names> (coefficients.h), which
///    gives `kLanes`, `Coefficients<T>` and `coefficients()`:
/// \code
///   struct IntegratorCoefficientNames {
///     enum : std::size_t { kGain, kCoefficients };
///   };
///   class Integrator final : public FusedBlock<Integrator, Filter>,
///                            public LaneCoefficients<IntegratorCoefficientNames> {
///    public:
///     // by name (a missing one does not compile), with every check of the constructor, which
///     // calls it: set_coefficients(coefficients_of(p_));
///     static Coefficients<double> coefficients_of(const Params& p) {
///       Params::schema().validate(p);
///       return by_name(at<kGain>(p.gain));
///     }
///     // the state at the start of a run (do_initial_state below calls it)
///     static void initial_state_of(const Params& p, Span x0) { x0[0] = p.initial_output; }
///     template <class T>
///     static void calc_t(const Coefficients<T>& c, double t, const T* x, const T* u, T* y, T* dx)
///     {
///       if (y) y[0] = x[0];
///       if (dx) dx[0] = c[kGain] * u[0];
///     }
///   };
/// \endcode
///    T is double for one case and a SIMD batch (one lane per case) in the per-architecture
///    units, where the library instantiates make_lane_block<Integrator, Arch>. A discontinuity
///    is written as lane::Ops<T>::select; an optional `bool lanes_compatible(const Derived&)`
///    refuses lanes that cannot share a pass (a choice parameter that differs).
///
///    The same template, evaluated on dual numbers (dual.h), gives the block's exact Jacobians
///    (ContinuousBlock::jacobians(), what linearize() uses): one pass per state and per input.
///    A block whose calc_t uses lane::Ops<T>::map, which has no derivative, declares
///    `static constexpr bool kJacobian = false;` and is linearised by central differences.
///
/// The evaluation is called through the exact type Derived, so the compiler inlines it into each
/// hook: the simulator's per-stage call (`evaluate`) costs one virtual call per block, and
/// output() alone compiles to the output code alone. Plug-ins may use either way, or override
/// the hooks themselves; without the lane path a case runs in the scalar path.

#include <algorithm>
#include <vector>

#include "vsclab/core/block.h"
#include "vsclab/core/coefficients.h"
#include "vsclab/core/dual.h"
#include "vsclab/core/lanes.h"

namespace vsclab {

/// The Jacobians of B::calc_t at (t, x, u) over the coefficients `c`, exact: calc_t on dual
/// numbers, seeded with one state or input at a time (a column of A and C, or of B and D). With
/// `params`, indices of coefficients, also the derivatives along each of them, column-major:
/// ∂f/∂c into `df_dc` (num_states × params.size()), ∂g/∂c into `dg_dc` (ny × params.size()).
template <class B>
void dual_jacobians(const typename B::template Coefficients<double>& c, double t, ConstSpan x,
                    ConstSpan u, std::size_t ny, const BlockJacobians& out,
                    std::span<const std::size_t> params = {}, Span df_dc = {}, Span dg_dc = {}) {
  auto cd = coefficients_like<typename B::template Coefficients<Dual>>(c);
  for (std::size_t i = 0; i < c.size(); ++i) cd[i] = Dual(c[i]);
  const std::size_t nx = x.size(), nu = u.size();
  std::vector<Dual> xd(x.begin(), x.end()), ud(u.begin(), u.end()), yd(ny), dxd(nx);
  const auto column = [&](Dual& seed, Span F, Span G, std::size_t col) {
    seed.d = 1.0;
    B::calc_t(cd, t, xd.data(), ud.data(), yd.data(), nx ? dxd.data() : nullptr);
    seed.d = 0.0;
    for (std::size_t i = 0; i < nx; ++i) F[col * nx + i] = dxd[i].d;
    for (std::size_t i = 0; i < ny; ++i) G[col * ny + i] = yd[i].d;
  };
  for (std::size_t j = 0; j < nx; ++j) column(xd[j], out.A, out.C, j);
  for (std::size_t j = 0; j < nu; ++j) column(ud[j], out.B, out.D, j);
  for (std::size_t j = 0; j < params.size(); ++j) column(cd[params[j]], df_dc, dg_dc, j);
}

template <class Derived, class Interface>
class FusedBlock : public Interface {
 protected:
  using Interface::Interface;
  using Base = FusedBlock;

 private:
  static constexpr bool has_lanes() { return has_lane_coefficients<Derived>(); }
  static constexpr bool has_jacobian() {
    if constexpr (requires { Derived::kJacobian; })
      return has_lanes() && Derived::kJacobian;
    else
      return has_lanes();
  }
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  /// The one-case evaluation: calc_t<double> over the coefficients, or calc.
  void eval(double t, const double* x, const double* u, double* y, double* dx) const {
    if constexpr (has_lanes()) {
      Derived::calc_t(self().coefficients(), t, x, u, y, dx);
    } else {
      self().calc(t, ConstSpan(x, n(this->num_states())), ConstSpan(u, n(this->num_inputs())),
                  y ? Span(y, n(this->num_outputs())) : Span(),
                  dx ? Span(dx, n(this->num_states())) : Span());
    }
  }
  // flatten: the evaluation, and what it calls where visible, is inlined here (the per-stage
  // call); the three branches let the compiler drop the code of an output or derivative not
  // asked for.
  [[gnu::flatten]] void do_evaluate(double t, const double* x, const double* u, double* y,
                                    double* dx) const final {
    // Every block has an output (the base class checks it): the `y` tests fold away.
    if (this->num_outputs() < 1) __builtin_unreachable();
    if (y && dx)
      eval(t, x, u, y, dx);
    else if (y)
      eval(t, x, u, y, nullptr);
    else if (dx)
      eval(t, x, u, nullptr, dx);
  }
  /// Derived::initial_state_of(params(), x0) where the block has it (every registered block
  /// with a lane path: add_component), else zeros, as ContinuousBlock's default. A block may
  /// override it still.
  void do_initial_state(Span x0) const override {
    if constexpr (requires { &Derived::initial_state_of; }) {
      static_assert(
          requires(const Derived& d) { Derived::initial_state_of(d.params(), x0); },
          "a block's initial_state_of(const Params&, Span) is called with its params(): "
          "declare const Params& params() const");
      Derived::initial_state_of(self().params(), x0);
    } else {
      std::fill(x0.begin(), x0.end(), 0.0);
    }
  }
  void do_output(double t, ConstSpan x, ConstSpan u, Span y) const final {
    eval(t, x.data(), u.data(), y.data(), nullptr);
  }
  void do_derivatives(double t, ConstSpan x, ConstSpan u, Span dx) const final {
    eval(t, x.data(), u.data(), nullptr, dx.empty() ? nullptr : dx.data());
  }
  std::unique_ptr<const LaneBlock> do_make_lanes(std::span<const ContinuousBlock* const> lanes,
                                                 LaneArch arch) const final {
    if constexpr (has_lanes() && VSCLAB_HAVE_LANES) {
      std::vector<const Derived*> typed;
      for (const ContinuousBlock* b : lanes) {
        const auto* d = dynamic_cast<const Derived*>(b);
        if (!d) return nullptr;
        if (!do_lanes_compatible(*d)) return nullptr;
        typed.push_back(d);
      }
      const std::span<const Derived* const> all(typed);
      if (arch == LaneArch::Avx2) return make_lane_block<Derived, LaneArch::Avx2>(all);
      if (arch == LaneArch::Avx512) return make_lane_block<Derived, LaneArch::Avx512>(all);
    }
    return nullptr;
  }
  bool do_jacobians(double t, ConstSpan x, ConstSpan u, const BlockJacobians& out) const final {
    if constexpr (has_jacobian()) {
      dual_jacobians<Derived>(self().coefficients(), t, x, u, n(this->num_outputs()), out);
      return true;
    }
    return false;
  }
  bool do_lanes_compatible(const ContinuousBlock& other) const final {
    if constexpr (requires(const Derived& d) { self().lanes_compatible(d); }) {
      const auto* d = dynamic_cast<const Derived*>(&other);
      return d && self().lanes_compatible(*d);
    }
    return true;
  }
  static std::size_t n(int size) { return static_cast<std::size_t>(size); }
};

}  // namespace vsclab
