// Block kernels (block_kernel.h): for every block of the built-in catalog, with its defaults,
// the kernel gives the same bits as the virtual output() and derivatives(); a block without a
// registered kernel gets the generic one.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "vsclab/core/block_kernel.h"
#include "vsclab/core/catalog.h"
#include "vsclab/core/filter.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {
namespace {

std::vector<double> pseudo_random(std::size_t n, std::uint64_t seed) {
  std::vector<double> v(n);
  for (auto& x : v) {
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    x = static_cast<double>(seed >> 11) * 0x1.0p-53 - 0.5;
  }
  return v;
}

/// The kernel of `b` against its virtual hooks, at a few (t, x, u).
void expect_same_as_virtual(const ContinuousBlock& b, const std::string& what) {
  const BlockKernel k = find_block_kernel(b);
  ASSERT_NE(k, nullptr);
  const auto ns = static_cast<std::size_t>(b.num_states()), ni = static_cast<std::size_t>(b.num_inputs()),
             no = static_cast<std::size_t>(b.num_outputs());
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const double t = 0.37 * static_cast<double>(seed);
    std::vector<double> x = pseudo_random(ns, seed), u = pseudo_random(ni, seed + 100);
    b.initial_state(x);  // a meaningful state (the pantograph's equilibrium), then disturbed
    for (std::size_t i = 0; i < ns; ++i) x[i] += 1e-3 * pseudo_random(ns, seed + 7)[i];
    std::vector<double> y1(no), y2(no), dx1(ns), dx2(ns);
    b.output(t, x, u, y1);
    b.derivatives(t, x, u, dx1);
    k(b, t, x.data(), u.data(), y2.data(), dx2.data());
    EXPECT_EQ(y1, y2) << what;
    EXPECT_EQ(dx1, dx2) << what;
    std::vector<double> y3(no), dx3(ns);
    k(b, t, x.data(), u.data(), y3.data(), nullptr);  // output only
    k(b, t, x.data(), u.data(), nullptr, dx3.data());  // derivatives only
    EXPECT_EQ(y1, y3) << what;
    EXPECT_EQ(dx1, dx3) << what;
  }
}

TEST(coreBlockKernel, BuiltinKernelsGiveTheVirtualCallsBits) {
  const Catalog cat = make_builtin_catalog();
  for (const auto& [name, e] : cat.plants.entries()) expect_same_as_virtual(*cat.plants.create(name), "plant " + name);
  for (const auto& [name, e] : cat.actuators.entries())
    expect_same_as_virtual(*cat.actuators.create(name), "actuator " + name);
  for (const auto& [name, e] : cat.filters.entries()) expect_same_as_virtual(*cat.filters.create(name), "filter " + name);
}

TEST(coreBlockKernel, BuiltinBlocksRegisterTheirOwnKernel) {
  const Catalog cat = make_builtin_catalog();
  // The generic kernel is the one of a block type nobody registered.
  struct Unregistered final : Filter {
    Unregistered() : Filter("unregistered", 1, 1, 1, false) {}
    void do_derivatives(double, ConstSpan x, ConstSpan u, Span dx) const override { dx[0] = u[0] - x[0]; }
    void do_output(double, ConstSpan x, ConstSpan, Span y) const override { y[0] = 2.0 * x[0]; }
  };
  const Unregistered un;
  const BlockKernel generic = find_block_kernel(un);
  expect_same_as_virtual(un, "unregistered filter");
  for (const auto& [name, e] : cat.filters.entries()) EXPECT_NE(find_block_kernel(*cat.filters.create(name)), generic) << name;
  for (const auto& [name, e] : cat.actuators.entries())
    EXPECT_NE(find_block_kernel(*cat.actuators.create(name)), generic) << name;
  for (const auto& [name, e] : cat.plants.entries()) EXPECT_NE(find_block_kernel(*cat.plants.create(name)), generic) << name;
}

}  // namespace
}  // namespace vsclab
