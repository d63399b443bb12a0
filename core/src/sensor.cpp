#include "vsclab/core/sensor.h"

#include <cmath>
#include <numbers>

namespace vsclab {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index);
  return static_cast<double>(h >> 11) * 0x1.0p-53;  // 53 random bits → [0, 1)
}

const ParamSchema<SensorParams>& SensorParams::schema() {
  static const auto s =
      ParamSchema<SensorParams>("sensor")
          .choice("noise", &SensorParams::noise, {"none", "uniform", "gaussian"},
                  "measurement noise distribution")
          .real("amplitude", &SensorParams::amplitude, "output unit", Range::non_negative(),
                "half-width of uniform noise: n in [-amplitude, amplitude]")
          .real("std_dev", &SensorParams::std_dev, "output unit", Range::non_negative(),
                "standard deviation of Gaussian noise")
          .real("sample_period_s", &SensorParams::sample_period_s, "s", Range::non_negative(),
                "measurement sample period, the measurement is held in between; 0: every "
                "integration step")
          .real("noise_period_s", &SensorParams::noise_period_s, "s", Range::non_negative(),
                "the noise value is held for this long; 0: a new value at every measurement")
          .real("quantization_step", &SensorParams::quantization_step, "output unit",
                Range::non_negative(), "quantization step of the measurement; 0: none")
          .integer("seed", &SensorParams::seed, "-", Range::non_negative(), "noise seed");
  return s;
}

Sensor::Sensor(const Params& p) : p_(p) {
  Params::schema().validate(p_);
  noise_ = p_.noise == "uniform"    ? Noise::Uniform
           : p_.noise == "gaussian" ? Noise::Gaussian
                                    : Noise::None;
  exact_ = noise_ == Noise::None && p_.quantization_step == 0.0;
}

void Sensor::measure_noisy(std::uint64_t j, ConstSpan y, Span y_meas) const {
  const auto seed = static_cast<std::uint64_t>(p_.seed);
  for (std::size_t c = 0; c < y.size(); ++c) {
    double n = 0.0;
    if (noise_ == Noise::Uniform) {
      n = p_.amplitude * (2.0 * counter_uniform(seed, 2 * c, j) - 1.0);
    } else if (noise_ == Noise::Gaussian) {
      // Box–Muller on two independent counter streams.
      const double u1 = 1.0 - counter_uniform(seed, 2 * c, j);  // (0, 1]
      const double u2 = counter_uniform(seed, 2 * c + 1, j);
      n = p_.std_dev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    double v = y[c] + n;
    if (p_.quantization_step > 0.0) v = p_.quantization_step * std::round(v / p_.quantization_step);
    y_meas[c] = v;
  }
}

}  // namespace vsclab
