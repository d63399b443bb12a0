#include "vsclab/core/sources/noise_source.h"

#include <cmath>
#include <memory>
#include <span>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/core/counter_random.h"

namespace vsclab {
namespace {

// The counter streams of the noise source: far from the sensor's (2c and 2c + 1 for channel c),
// so a source and a sensor that share a seed do not draw the same numbers.
constexpr std::uint64_t kStreamU1 = 0x6e6f697365000000ULL;  // "noise" in ASCII, shifted
constexpr std::uint64_t kStreamU2 = kStreamU1 + 1;

// floor(t / period_s) as a counter index, saturated so that an extreme (or NaN) t cannot make
// the integer conversion undefined. Two's complement makes negative indices distinct counters.
std::uint64_t hold_index(double t, double period_s) {
  constexpr double kLimit = 9.0e18;
  double j = std::floor(t / period_s);
  if (!(std::fabs(j) <= kLimit)) j = std::signbit(j) ? -kLimit : kLimit;
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(j));
}

}  // namespace

const ParamSchema<NoiseSourceParams>& NoiseSourceParams::schema() {
  using P = NoiseSourceParams;
  const Range nn = Range::non_negative();
  static const auto s =
      ParamSchema<P>(NoiseSource::kName)
          .choice("distribution", &P::distribution, {"uniform", "gaussian"},
                  "distribution of the held values")
          .real("amplitude", &P::amplitude, "signal unit", nn,
                "half-width of uniform noise: n - mean in [-amplitude, amplitude]")
          .real("std_dev", &P::std_dev, "signal unit", nn, "standard deviation of Gaussian noise")
          .real("period_s", &P::period_s, "s", Range::positive(),
                "each value is held for period_s (the band limit, about 1 / (2 period_s))")
          .integer("seed", &P::seed, "-", nn, "noise seed")
          .real("mean", &P::mean, "signal unit", Range::any(), "mean value");
  return s;
}

NoiseSource::NoiseSource(const Params& p)
    : Source(kName, 0), p_(p), gaussian_(p.distribution == "gaussian") {
  Params::schema().validate(p_);
  key1_ = counter_key(static_cast<std::uint64_t>(p_.seed), kStreamU1);
  key2_ = counter_key(static_cast<std::uint64_t>(p_.seed), kStreamU2);
}

double NoiseSource::value(double t) const {
  const std::uint64_t j = hold_index(t, p_.period_s);
  const double u1 = counter_uniform_keyed(key1_, j);  // [0, 1)
  if (!gaussian_) return p_.mean + p_.amplitude * (2.0 * u1 - 1.0);
  // Box–Muller on two independent streams.
  const double z = box_muller(u1, counter_uniform_keyed(key2_, j));
  return p_.mean + p_.std_dev * z;
}

std::unique_ptr<const LaneSource> NoiseSource::do_make_lanes(std::span<const Source* const> lanes,
                                                             LaneArch) const {
  return lane_by_lane<NoiseSource>(lanes);
}

namespace builtin {
void register_noise_source(Catalog& c) {
  add_component<NoiseSource>(
      c.sources, "seeded noise (uniform or gaussian) held for period_s, a pure function of t");
}
}  // namespace builtin
}  // namespace vsclab
