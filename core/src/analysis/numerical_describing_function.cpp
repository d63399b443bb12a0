#include "vsclab/core/analysis/numerical_describing_function.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "vsclab/core/error.h"

namespace vsclab::analysis {

std::complex<double> numerical_describing_function(const Controller& law, double a, double omega,
                                                   const NumericalDescribingFunctionOptions& o) {
  if (law.input() != ControllerInput::SlidingVariable || law.num_states() != 0 ||
      law.num_inputs() != 1 || law.num_outputs() != 1)
    throw ConfigError(law.type_name() +
                      ": a numerical describing function needs a scalar law on sigma without "
                      "continuous states");
  if (!(a > 0.0) || !(omega > 0.0) || o.samples_per_period < 1 || o.periods < 1 ||
      o.settle_periods < 0)
    throw ConfigError(fmt::format(
        "numerical describing function: a = {} and omega = {} must be > 0, samples_per_period "
        "= {} and periods = {} >= 1, settle_periods = {} >= 0",
        a, omega, o.samples_per_period, o.periods, o.settle_periods));
  const double T = 2.0 * std::numbers::pi / (omega * o.samples_per_period);
  std::vector<double> memory(static_cast<std::size_t>(law.memory_size()));
  double sigma = 0.0, zero = 0.0, u = 0.0;
  auto sample_at = [&](std::int64_t k) {
    const double t = static_cast<double>(k) * T;
    sigma = a * std::sin(omega * t);
    return ControllerSample{t, T, ConstSpan(&sigma, 1), ConstSpan(&zero, 1), ConstSpan(&sigma, 1),
                            {}};
  };
  law.reset(sample_at(0), memory, Span());
  const std::int64_t first = static_cast<std::int64_t>(o.settle_periods) * o.samples_per_period;
  const std::int64_t end = first + static_cast<std::int64_t>(o.periods) * o.samples_per_period;
  std::complex<double> U = 0.0;
  for (std::int64_t k = 0; k < end; ++k) {
    law.sample(sample_at(k), memory, ConstSpan(), Span(&u, 1));
    if (k < first) continue;
    const double phase = omega * static_cast<double>(k) * T;
    U += u * std::complex<double>(std::sin(phase), std::cos(phase));
  }
  U *= 2.0 / static_cast<double>(end - first);
  return -U / a;
}

}  // namespace vsclab::analysis
