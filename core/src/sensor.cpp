#include "vsclab/core/sensor.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace vsclab {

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

Sensor::NoiseDraw Sensor::noise_draw(int channel) const {
  const auto seed = static_cast<std::uint64_t>(p_.seed);
  const auto c = static_cast<std::uint64_t>(channel);
  NoiseDraw d;
  if (noise_ == Noise::Uniform) {
    d.kind = NoiseDraw::Kind::Uniform;
    d.scale = at(p_.amplitude, channel);
  } else if (noise_ == Noise::Gaussian) {  // Box–Muller on two independent counter streams
    d.kind = NoiseDraw::Kind::Gaussian;
    d.scale = at(p_.std_dev, channel);
  }
  // counter_key(seed, 2c) and, for the Gaussian's second stream, counter_key(seed, 2c + 1), the
  // seed hashed once: Sensor::noise hashes no more than before the keys (uniform 3, Gaussian 5).
  if (d.kind == NoiseDraw::Kind::None) return d;
  const std::uint64_t hashed = splitmix64(seed);
  d.key1 = splitmix64(hashed ^ (2 * c));
  if (d.kind == NoiseDraw::Kind::Gaussian) d.key2 = splitmix64(hashed ^ (2 * c + 1));
  return d;
}

double Sensor::noise(int channel, std::uint64_t j) const { return noise_draw(channel)(j); }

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
