#pragma once
/// \file noise_source.h
/// Seeded band-limited noise: a random value held for period_s (a zero-order hold of white
/// noise, as a Simulink random source with a sample time):
///
///   n(t) = mean + w_j,   j = floor(t / period_s)   (floor, so negative t is fine),
///   w_j uniform in [−amplitude, amplitude]   (distribution = "uniform"), or
///   w_j Gaussian with standard deviation std_dev   (distribution = "gaussian").
///
/// The hold is the band limit: the spectrum of n is that of white noise times
/// sinc²(π f period_s), flat up to about 1/(2 period_s) with its first zero at 1/period_s.
///
/// w_j is counter-based, like the sensor's noise (sensor.h): a pure function of (seed, j) made
/// by counter_uniform (a SplitMix64 hash), so the source has no state and n(t) is the same
/// whenever and on whichever thread it is evaluated. Its streams are not the sensor's, so a
/// noise source and a sensor with the same seed draw independent values.
/// derivative_order() is 0: ṙ and r̈ are not given (held noise has no useful derivative).

#include <cstdint>
#include <string>

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

struct NoiseSourceParams {
  std::string distribution = "uniform";  ///< uniform | gaussian
  double amplitude = 1.0;                ///< half-width of uniform noise [signal unit]
  double std_dev = 1.0;                  ///< standard deviation of Gaussian noise [signal unit]
  double period_s = 0.01;                ///< each value is held this long, > 0 [s]
  std::int64_t seed = 1;                 ///< >= 0
  double mean = 0.0;                     ///< [signal unit]
  static const ParamSchema<NoiseSourceParams>& schema();
};

class NoiseSource final : public Source {
 public:
  using Params = NoiseSourceParams;
  static constexpr const char* kName = "noise";
  explicit NoiseSource(const Params& p = {});
  const Params& params() const { return p_; }
  /// n(t), evaluate(t).value (W noise sources side by side evaluate lane by lane: make_lanes).
  double value(double t) const;

 private:
  SourceValue do_evaluate(double t) const override { return {value(t), 0.0, 0.0}; }
  std::unique_ptr<const LaneSource> do_make_lanes(std::span<const Source* const> lanes,
                                                  LaneArch arch) const override;
  Params p_;
  bool gaussian_;
  std::uint64_t key1_, key2_;  ///< the keys of its two counter streams (counter_key)
};

}  // namespace vsclab
