#include "vsclab/core/block_kernel.h"

#include <map>
#include <mutex>
#include <typeindex>

namespace vsclab {
namespace {

void generic_kernel(const ContinuousBlock& b, double t, const double* x, const double* u, double* y, double* dx) {
  const ConstSpan xs(x, static_cast<std::size_t>(b.num_states())), us(u, static_cast<std::size_t>(b.num_inputs()));
  if (y) b.output(t, xs, us, Span(y, static_cast<std::size_t>(b.num_outputs())));
  if (dx) b.derivatives(t, xs, us, Span(dx, static_cast<std::size_t>(b.num_states())));
}

struct KernelRegistry {
  std::mutex mutex;
  std::map<std::type_index, BlockKernel> kernels;
};

KernelRegistry& kernel_registry() {
  static KernelRegistry r;
  return r;
}

}  // namespace

void register_block_kernel(const std::type_info& type, BlockKernel kernel) {
  KernelRegistry& r = kernel_registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.kernels.emplace(std::type_index(type), kernel);
}

BlockKernel find_block_kernel(const ContinuousBlock& block) {
  KernelRegistry& r = kernel_registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.kernels.find(std::type_index(typeid(block)));
  return it != r.kernels.end() ? it->second : &generic_kernel;
}

}  // namespace vsclab
