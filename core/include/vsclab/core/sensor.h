#pragma once
/// \file sensor.h
/// The sensor between the plant output and the controller:
///   y_meas(t_k) = Q( y(t_k) + n_j ),   j = floor((t_k − t0) / noise_period_s),
/// sampled every sample_period_s and held in between (0: every integration step). The noise
/// n_j is uniform in [-amplitude, amplitude], or Gaussian with standard deviation std_dev, or
/// zero, and is itself held for noise_period_s (0: a new value at every measurement) — the
/// "band-limited" noise of a Simulink random source with a sample time. Q rounds to a multiple
/// of quantization_step (0: none).
///
/// The noise is counter-based: n_j is a pure function of (seed, j, channel), so the sensor has
/// no hidden state, runs are reproducible, and a case in a parallel sweep gets the same noise
/// whichever thread runs it.

#include <cstdint>
#include <string>

#include "vsclab/core/params.h"
#include "vsclab/core/span.h"

namespace vsclab {

struct SensorParams {
  std::string noise = "none";      ///< none | uniform | gaussian
  double amplitude = 0.0;          ///< uniform half-width [output unit]
  double std_dev = 0.0;            ///< Gaussian standard deviation [output unit]
  double sample_period_s = 0.0;    ///< measurement sample-and-hold period [s], 0: every step
  double noise_period_s = 0.0;     ///< the noise is held this long [s], 0: new at each measurement
  double quantization_step = 0.0;  ///< [output unit], 0: none
  std::int64_t seed = 1;
  static const ParamSchema<SensorParams>& schema();
};

class Sensor {
 public:
  using Params = SensorParams;
  explicit Sensor(const Params& p = {});
  const Params& params() const { return p_; }
  double sample_period_s() const { return p_.sample_period_s; }
  double noise_period_s() const { return p_.noise_period_s; }
  /// The measurement of the true output `y` with noise sample number `j`. Without noise and
  /// quantization it is y + 0, done inline (it is called at every sensor sample of a run).
  void measure(std::uint64_t j, ConstSpan y, Span y_meas) const {
    if (!exact_) return measure_noisy(j, y, y_meas);
    for (std::size_t c = 0; c < y.size(); ++c) y_meas[c] = y[c] + 0.0;
  }

 private:
  void measure_noisy(std::uint64_t j, ConstSpan y, Span y_meas) const;
  enum class Noise { None, Uniform, Gaussian };
  Params p_;
  Noise noise_;
  bool exact_ = false;  ///< no noise, no quantization
};

/// Counter-based uniform random number in [0, 1): a SplitMix64 hash of (seed, stream, index).
double counter_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace vsclab
