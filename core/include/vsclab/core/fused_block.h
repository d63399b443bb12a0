#pragma once
/// \file fused_block.h
/// FusedBlock<Derived, Interface>: write a block as one function, `calc()`, that computes the
/// output and the derivatives together, and get the three evaluation hooks of ContinuousBlock
/// (do_evaluate, do_output, do_derivatives) from it.
///
/// \code
///   class Integrator final : public FusedBlock<Integrator, Filter> {
///    public:
///     explicit Integrator(const Params& p) : FusedBlock(kName, 1, 1, 1, false), p_(p) {}
///     /// y = x, ẋ = K u. `y` or `dx` is empty when it is not wanted.
///     void calc(double, ConstSpan x, ConstSpan u, Span y, Span dx) const {
///       if (!y.empty()) y[0] = x[0];
///       if (!dx.empty()) dx[0] = p_.gain * u[0];
///     }
///   };
/// \endcode
///
/// `calc` is called through the exact type Derived, so the compiler inlines it into each hook:
/// the simulator's per-stage call (`evaluate`) costs one virtual call per block, and output()
/// alone (empty `dx`) compiles to the output code alone. Derived must be final-safe: it is the
/// most derived type whenever calc is reached. Blocks that need more than one scalar type (the
/// ensemble path) extend this class; plug-ins may use it or override the hooks themselves.

#include "vsclab/core/block.h"

namespace vsclab {

template <class Derived, class Interface>
class FusedBlock : public Interface {
 protected:
  using Interface::Interface;
  using Base = FusedBlock;

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
  // flatten: calc, and what it calls where visible, is inlined here (the per-stage call); the
  // three branches let the compiler drop the code of an output or derivative not asked for.
  [[gnu::flatten]] void do_evaluate(double t, const double* x, const double* u, double* y,
                                    double* dx) const final {
    // Every block has an output (the base class checks it): calc's `y.empty()` tests fold away.
    if (this->num_outputs() < 1) __builtin_unreachable();
    const ConstSpan xs(x, n(this->num_states())), us(u, n(this->num_inputs()));
    if (y && dx)
      self().calc(t, xs, us, Span(y, n(this->num_outputs())), Span(dx, n(this->num_states())));
    else if (y)
      self().calc(t, xs, us, Span(y, n(this->num_outputs())), Span());
    else if (dx)
      self().calc(t, xs, us, Span(), Span(dx, n(this->num_states())));
  }
  void do_output(double t, ConstSpan x, ConstSpan u, Span y) const final {
    self().calc(t, x, u, y, Span());
  }
  void do_derivatives(double t, ConstSpan x, ConstSpan u, Span dx) const final {
    self().calc(t, x, u, Span(), dx);
  }
  static std::size_t n(int size) { return static_cast<std::size_t>(size); }
};

}  // namespace vsclab
