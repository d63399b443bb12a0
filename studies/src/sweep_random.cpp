#include "vsclab/studies/sweep_random.h"

#include <cmath>
#include <numbers>

#include "vsclab/core/sensor.h"

namespace vsclab {
std::uint64_t stable_hash(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

const std::vector<std::string>& random_distribution_names() {
  static const std::vector<std::string> names = {"uniform", "uniform_rel", "normal", "normal_rel",
                                                 "integers"};
  return names;
}

double draw_random(const RandomParam& p, std::uint64_t seed, const std::string& sweep,
                   std::uint64_t index) {
  const std::uint64_t stream = stable_hash(sweep + "/" + (p.group.empty() ? p.key : p.group));
  const double u = counter_uniform(seed, stream, 2 * index);
  auto gauss = [&] {
    const double u2 = counter_uniform(seed, stream, 2 * index + 1);
    return std::sqrt(-2.0 * std::log1p(-u)) * std::cos(2.0 * std::numbers::pi * u2);
  };
  if (p.dist == "uniform") return p.a + (p.b - p.a) * u;
  if (p.dist == "uniform_rel") return p.base_value * (1.0 + p.a * (2.0 * u - 1.0));
  if (p.dist == "normal") return p.a + p.b * gauss();
  if (p.dist == "normal_rel") return p.base_value * (1.0 + p.a * gauss());
  // integers
  const double v = p.a + std::floor((p.b - p.a + 1.0) * u);
  return std::min(v, p.b);
}

}  // namespace vsclab
