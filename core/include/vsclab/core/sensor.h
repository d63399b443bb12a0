#pragma once
/// \file sensor.h
/// The sensor between the plant output (plus the output disturbance) and the controller, one
/// channel per plant output:
///   y_meas,c(t_k) = Q_c( y_c(t_k) + n_c,j ),   j = floor((t_k − t0) / noise_period_s,c),
/// channel c sampled every sample_period_s,c and held in between (0: every integration step).
/// The noise n_c,j is uniform in [-amplitude_c, amplitude_c], or Gaussian with standard
/// deviation std_dev_c, or zero, and is itself held for noise_period_s,c (0: a new value at
/// every measurement) — the "band-limited" noise of a Simulink random source with a sample
/// time. Q_c rounds to a multiple of quantization_step_c (0: none). Each per-channel parameter
/// is a list with one value for every channel, or one value per channel.
///
/// The noise is counter-based: n_c,j is a pure function of (seed, channel, j), so the sensor
/// has no hidden state, runs are reproducible, and a case in a parallel sweep gets the same
/// noise whichever thread runs it.

#include <cstdint>
#include <string>
#include <vector>

#include "vsclab/core/counter_random.h"
#include "vsclab/core/params.h"
#include "vsclab/core/span.h"

namespace vsclab {

struct SensorParams {
  std::string noise = "none";                  ///< none | uniform | gaussian
  std::vector<double> amplitude{0.0};          ///< uniform half-width, per channel [output unit]
  std::vector<double> std_dev{0.0};            ///< Gaussian standard deviation [output unit]
  std::vector<double> sample_period_s{0.0};    ///< sample-and-hold period [s], 0: every step
  std::vector<double> noise_period_s{0.0};     ///< noise hold [s], 0: new at each measurement
  std::vector<double> quantization_step{0.0};  ///< [output unit], 0: none
  std::int64_t seed = 1;
  static const ParamSchema<SensorParams>& schema();
};

class Sensor {
 public:
  using Params = SensorParams;
  explicit Sensor(const Params& p = {});
  const Params& params() const { return p_; }
  /// Throws ParamError unless every per-channel list has one entry or `channels` entries.
  void check_channels(int channels) const;
  double sample_period_s(int channel) const { return at(p_.sample_period_s, channel); }
  double noise_period_s(int channel) const { return at(p_.noise_period_s, channel); }
  /// The measurement of channel `c` of the true output `y` with noise sample number `j`.
  /// Without noise and quantization it is y + 0, done inline (it is called at every sensor
  /// sample of a run).
  double measure(int c, std::uint64_t j, double y) const {
    if (!exact_) return measure_noisy(c, j, y);
    return y + 0.0;
  }
  /// Without noise and quantization (measure() is then y + 0).
  bool exact() const { return exact_; }
  /// The noise n_c,j of channel `c`'s sample `j` (0 without noise): a pure function of (seed,
  /// c, j), so a caller that holds a noise sample over several measurements may draw it once.
  double noise(int c, std::uint64_t j) const;
  /// Channel c's noise as counter draws (counter_random.h), its streams' keys hashed once:
  /// noise(c, j) is noise_draw(c)(j). An ensemble keeps one per lane and channel.
  struct NoiseDraw {
    enum class Kind { None, Uniform, Gaussian };
    Kind kind = Kind::None;
    double scale = 0.0;                ///< the amplitude (uniform) or the standard deviation
    std::uint64_t key1 = 0, key2 = 0;  ///< the keys of the channel's streams 2c and 2c + 1
    /// n_c,j: amplitude · (2u − 1), or std_dev · box_muller(u1, u2), or 0.
    double operator()(std::uint64_t j) const {
      if (kind == Kind::Uniform) return scale * (2.0 * counter_uniform_keyed(key1, j) - 1.0);
      if (kind == Kind::Gaussian)
        return scale * box_muller(counter_uniform_keyed(key1, j), counter_uniform_keyed(key2, j));
      return 0.0;
    }
  };
  NoiseDraw noise_draw(int c) const;
  /// Q_c(y + n): the measurement of `y` with the noise value `n`; measure(c, j, y) is
  /// with_noise(c, y, noise(c, j)) for a sensor that is not exact().
  double with_noise(int c, double y, double n) const;

 private:
  static double at(const std::vector<double>& v, int c) {
    return v.size() == 1 ? v[0] : v[static_cast<std::size_t>(c)];
  }
  double measure_noisy(int c, std::uint64_t j, double y) const;
  enum class Noise { None, Uniform, Gaussian };
  Params p_;
  Noise noise_;
  bool exact_ = false;  ///< no noise, no quantization
};

}  // namespace vsclab
