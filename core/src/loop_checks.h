#pragma once
/// \file loop_checks.h
/// (internal) What the Simulator constructor checks of a loop and its settings before any run:
/// the sizes along the loop, what the controller reads (the measurement or σ), the surface, the
/// references and disturbances, the sensor's channels, the plant's metrics; and the time grid of
/// the sampled elements (every period an integer multiple of the step).

#include <cstdint>
#include <limits>
#include <vector>

#include "vsclab/core/closed_loop.h"
#include "vsclab/core/run_settings.h"

namespace vsclab::detail {

/// One sensor channel's clock: measured every `every` steps, its noise held `noise_every`.
struct ChannelClock {
  std::int64_t every = 1, noise_every = 0;
  std::int64_t to_sample = 0, to_noise = 0, noise_j = 0, sample_j = 0;
  /// The channel's noise as counter draws (Sensor::noise_draw, its keys hashed once per
  /// Simulator), and the last noise sample drawn, its number and value: a sample held over
  /// several measurements (noise_period_s) is drawn once (the draw is a pure function).
  Sensor::NoiseDraw draw;
  std::uint64_t drawn_j = std::numeric_limits<std::uint64_t>::max();
  double drawn = 0.0;

  /// Advances to step k (called at every k in order); true when the channel is measured at k,
  /// then `j` is its noise sample number (k / noise_every, or the measurement number).
  bool tick(std::int64_t k, std::uint64_t& j) {
    const bool due = to_sample-- == 0;
    if (due) to_sample = every - 1;
    if (noise_every > 0 && k > 0 && --to_noise == 0) to_noise = noise_every, ++noise_j;
    if (due) j = static_cast<std::uint64_t>(noise_every > 0 ? noise_j : sample_j), ++sample_j;
    return due;
  }
};

/// How many steps each sampled element waits: the time grid of one run.
struct Schedule {
  std::int64_t steps = 0, ctrl_every = 1, decimation = 1;
  std::vector<ChannelClock> sensor;  ///< one clock per measured channel, reset for each run
};

/// Throws ConfigError/ParamError for a loop that cannot run (see the file comment).
void check_loop(const ClosedLoop& loop);
/// The time grid; throws ParamError for a period that is not a multiple of the step.
Schedule schedule_of(const ClosedLoop& loop, const RunSettings& s);

}  // namespace vsclab::detail
