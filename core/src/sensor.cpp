#include "vsclab/core/sensor.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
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
  using P = SensorParams;
  constexpr auto kAny = std::numeric_limits<std::size_t>::max();
  const Range nn = Range::non_negative();
  static const auto s =
      ParamSchema<P>("sensor")
          .choice("noise", &P::noise, {"none", "uniform", "gaussian"},
                  "measurement noise distribution")
          .reals("amplitude", &P::amplitude, "output unit", nn, 1, kAny,
                 "half-width of uniform noise: n in [-amplitude, amplitude]; one value for every "
                 "channel or one per channel (as for every list below)")
          .reals("std_dev", &P::std_dev, "output unit", nn, 1, kAny,
                 "standard deviation of Gaussian noise")
          .reals("sample_period_s", &P::sample_period_s, "s", nn, 1, kAny,
                 "measurement sample period, the measurement is held in between; 0: every "
                 "integration step")
          .reals("noise_period_s", &P::noise_period_s, "s", nn, 1, kAny,
                 "the noise value is held for this long; 0: a new value at every measurement")
          .reals("quantization_step", &P::quantization_step, "output unit", nn, 1, kAny,
                 "quantization step of the measurement; 0: none")
          .integer("seed", &P::seed, "-", Range::non_negative(), "noise seed");
  return s;
}

Sensor::Sensor(const Params& p) : p_(p) {
  Params::schema().validate(p_);
  noise_ = p_.noise == "uniform"    ? Noise::Uniform
           : p_.noise == "gaussian" ? Noise::Gaussian
                                    : Noise::None;
  bool quantized = false;
  for (double q : p_.quantization_step) quantized |= q > 0.0;
  exact_ = noise_ == Noise::None && !quantized;
}

void Sensor::check_channels(int channels) const {
  const auto n = static_cast<std::size_t>(channels);
  auto check = [&](const char* key, const std::vector<double>& v) {
    if (v.size() != 1 && v.size() != n)
      throw ParamError("sensor", key, to_string(ParamValue(v)),
                       fmt::format("must have 1 value (every channel) or {} (one per plant "
                                   "output); it has {}",
                                   channels, v.size()));
  };
  check("amplitude", p_.amplitude);
  check("std_dev", p_.std_dev);
  check("sample_period_s", p_.sample_period_s);
  check("noise_period_s", p_.noise_period_s);
  check("quantization_step", p_.quantization_step);
}

double Sensor::noise(int channel, std::uint64_t j) const {
  const auto seed = static_cast<std::uint64_t>(p_.seed);
  const auto c = static_cast<std::uint64_t>(channel);
  if (noise_ == Noise::Uniform)
    return at(p_.amplitude, channel) * (2.0 * counter_uniform(seed, 2 * c, j) - 1.0);
  if (noise_ == Noise::Gaussian)  // Box–Muller on two independent counter streams
    return at(p_.std_dev, channel) *
           box_muller(counter_uniform(seed, 2 * c, j), counter_uniform(seed, 2 * c + 1, j));
  return 0.0;
}

double Sensor::with_noise(int channel, double y, double n) const {
  double v = y + n;
  const double q = at(p_.quantization_step, channel);
  if (q > 0.0) v = q * std::round(v / q);
  return v;
}

double Sensor::measure_noisy(int channel, std::uint64_t j, double y) const {
  return with_noise(channel, y, noise(channel, j));
}

}  // namespace vsclab
