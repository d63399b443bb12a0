#pragma once
/// \file block_kernel.h
/// Block kernels: a block's output and derivative as one plain function, for the simulator's
/// per-stage path.
///
/// The simulator evaluates every block of the chain at every stage of every step. Through the
/// virtual hooks that is two calls per block (output, then derivatives), each with spans on the
/// stack. A kernel does both in one call, with raw pointers, and with the block's own hooks
/// inlined: `block_kernel<B>` is compiled with the exact (final) type B, so the compiler calls
/// B's do_output/do_derivatives directly. Same functions, same arguments, same order: the
/// results are the same bits as through the virtual calls.
///
/// A final block class opts in with VSCLAB_BLOCK_KERNEL_FRIEND(MyFilter); in its class body and
/// a registration, once, e.g. in its constructor:
///   static const bool kernel = (register_block_kernel<MyFilter>(), true);
/// Blocks without a registered kernel (plug-ins compiled before this existed, non-final
/// classes) get the generic kernel, which makes the two virtual calls: nothing changes for
/// them. The plug-in ABI (block.h, plant.h, actuator.h, filter.h, controller.h) is unchanged.

#include <type_traits>
#include <typeinfo>

#include "vsclab/core/block.h"

namespace vsclab {

/// y = g(t, x, u) if `y` is not null, then ẋ = f(t, x, u) if `dx` is not null; x, u, y and dx
/// hold num_states(), num_inputs(), num_outputs() and num_states() values.
using BlockKernel = void (*)(const ContinuousBlock& block, double t, const double* x, const double* u, double* y,
                             double* dx);

/// The kernel of blocks whose dynamic type is exactly B: B's own hooks, called directly (B
/// grants access with VSCLAB_BLOCK_KERNEL_FRIEND(B) in its class body).
template <class B>
void block_kernel(const ContinuousBlock& block, double t, const double* x, const double* u, double* y, double* dx) {
  static_assert(std::is_final_v<B>, "a block kernel is for a final class (the lookup is by exact type)");
  const B& b = static_cast<const B&>(block);
  const ConstSpan xs(x, static_cast<std::size_t>(b.num_states())), us(u, static_cast<std::size_t>(b.num_inputs()));
  if (y) b.B::do_output(t, xs, us, Span(y, static_cast<std::size_t>(b.num_outputs())));
  if (dx) b.B::do_derivatives(t, xs, us, Span(dx, static_cast<std::size_t>(b.num_states())));
}

/// In the body of a final block class B: lets block_kernel<B> call B's private hooks.
#define VSCLAB_BLOCK_KERNEL_FRIEND(B)                                                                    \
  friend void ::vsclab::block_kernel<B>(const ::vsclab::ContinuousBlock&, double, const double*, const double*, \
                                        double*, double*)

/// Registers the kernel of the exact type `type` (thread-safe; a second registration of the
/// same type is ignored).
void register_block_kernel(const std::type_info& type, BlockKernel kernel);

template <class B>
void register_block_kernel() {
  register_block_kernel(typeid(B), &block_kernel<B>);
}

/// The kernel registered for the dynamic type of `block`, else the generic kernel (the virtual
/// output() and derivatives()). Never null.
BlockKernel find_block_kernel(const ContinuousBlock& block);

}  // namespace vsclab
