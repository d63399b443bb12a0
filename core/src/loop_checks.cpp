#include "loop_checks.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "vsclab/core/error.h"

namespace vsclab::detail {
namespace {

/// Number of steps h in `period`, which must be a positive integer multiple of h. The error
/// names the table the key belongs to (`component`: "run", "controller", "sensor"), so a study
/// loader can point at the line that set it.
std::int64_t multiple_of_step(double period, double h, const char* component, const char* key) {
  const double ratio = period / h;
  const auto n = static_cast<std::int64_t>(std::llround(ratio));
  if (n < 1 || std::fabs(ratio - static_cast<double>(n)) > 1e-6 * ratio)
    throw ParamError(component, key, fmt::format("{}", period),
                     fmt::format("must be a positive integer multiple of step_s = {} s", h));
  return n;
}

/// Sizes along the chain: controller outputs = inputs of filter 1, …, actuator outputs = plant
/// inputs.
void check_chain(const ClosedLoop& loop) {
  if (!loop.plant) throw ConfigError("closed loop: a plant is required");
  if (!loop.actuator)
    throw ConfigError("closed loop: an actuator is required (use \"ideal_gain\" for none)");
  if (!loop.controller) throw ConfigError("closed loop: a controller is required");
  for (std::size_t i = 0; i < loop.filters.size(); ++i)
    if (!loop.filters[i]) throw ConfigError(fmt::format("closed loop: filter {} is empty", i + 1));
  int width = loop.controller->num_outputs();
  std::string from = fmt::format("the controller ({})", loop.controller->type_name());
  auto feed = [&](int inputs, int outputs, const std::string& who) {
    if (inputs != width)
      throw ConfigError(fmt::format("closed loop: {} has {} input(s) but {} gives {} output(s)",
                                    who, inputs, from, width));
    width = outputs;
    from = who;
  };
  for (std::size_t i = 0; i < loop.filters.size(); ++i)
    feed(loop.filters[i]->num_inputs(), loop.filters[i]->num_outputs(),
         fmt::format("filter {} ({})", i + 1, loop.filters[i]->type_name()));
  feed(loop.actuator->num_inputs(), loop.actuator->num_outputs(),
       fmt::format("the actuator ({})", loop.actuator->type_name()));
  feed(loop.plant->num_inputs(), loop.plant->num_outputs(),
       fmt::format("the plant ({})", loop.plant->type_name()));
}

/// Runs `check`, a check of a block against the plant's measured channels; a ParamError it
/// throws gets the list of those channels (names, units) after its rule.
template <class F>
void check_against_outputs(const Plant& plant, F&& check) {
  try {
    check();
  } catch (const ParamError& e) {
    throw ParamError(e.component(), e.key(), e.value(),
                     fmt::format("{}; the plant ({}) measures {}", e.rule(), plant.type_name(),
                                 outputs_text(plant)));
  }
}

/// What the controller reads: the first num_inputs() measured channels, or σ of the slot.
void check_controller_input(const ClosedLoop& loop) {
  const Controller& c = *loop.controller;
  const int ny = loop.plant->num_outputs();
  const std::string who = fmt::format("the controller ({})", c.type_name());
  if (c.input() == ControllerInput::Measurement) {
    if (loop.surface)
      throw ConfigError(fmt::format(
          "closed loop: {} acts on the measurement, not on a sliding variable: a surface is for "
          "laws that act on sigma (smc1, super_twisting, vsc2, ...)",
          who));
    if (c.num_inputs() > ny)
      throw ConfigError(
          fmt::format("closed loop: {} reads {} measured channel(s) but the plant "
                      "({}) gives {} output(s)",
                      who, c.num_inputs(), loop.plant->type_name(), ny));
    return;
  }
  const int ns = loop.surface ? loop.surface->num_outputs() : 1;
  if (loop.surface) check_against_outputs(*loop.plant, [&] { loop.surface->check_channels(ny); });
  if (c.num_inputs() != ns)
    throw ConfigError(
        fmt::format("closed loop: {} acts on {} sliding variable(s) but the surface "
                    "({}) gives {}",
                    who, c.num_inputs(), loop.surface ? loop.surface->type_name() : "error", ns));
}

/// A list of sources for `channels` channels: none, one for all, or one per channel.
void check_sources(const std::vector<std::shared_ptr<const Source>>& sources, int channels,
                   const char* what, const char* per) {
  for (const auto& s : sources)
    if (!s) throw ConfigError(fmt::format("closed loop: {}: a source is empty", what));
  if (sources.size() > 1 && static_cast<int>(sources.size()) != channels)
    throw ConfigError(
        fmt::format("closed loop: {} has {} sources: give one (for every channel) or "
                    "{}, one per {}",
                    what, sources.size(), channels, per));
}

/// The reference: a single source gives r_i = r^(i), so it needs a derivative per extra channel.
void check_reference(const ClosedLoop& loop) {
  const int ny = loop.plant->num_outputs();
  check_sources(loop.reference, ny, "the reference", "measured channel");
  if (loop.reference.size() != 1 || ny == 1) return;
  const Source& r = *loop.reference[0];
  if (r.derivative_order() < ny - 1)
    throw ConfigError(fmt::format(
        "closed loop: the reference is one source ({}) for the plant's {} outputs, so channel i "
        "follows its i-th derivative (the phase-variable form), but it gives {} derivative(s) in "
        "closed form; give one reference per channel instead (reference = [..., ...])",
        r.type_name(), ny, r.derivative_order()));
}

void check_plant_metrics(const Plant& plant) {
  const auto signals = static_cast<int>(plant.metric_signal_names().size());
  for (const PlantMetric& m : plant.metrics())
    if (m.signal < 0 || m.signal >= signals || m.name.empty())
      throw ConfigError(
          fmt::format("plant ({}): metric \"{}\" reads metric signal {}, but the "
                      "plant has {} metric signal(s)",
                      plant.type_name(), m.name, m.signal, signals));
}

}  // namespace

void check_loop(const ClosedLoop& loop) {
  check_chain(loop);
  check_controller_input(loop);
  check_reference(loop);
  check_sources(loop.input_disturbance, loop.plant->num_inputs(), "the input disturbance",
                "plant input");
  check_sources(loop.output_disturbance, loop.plant->num_outputs(), "the output disturbance",
                "plant output");
  check_against_outputs(*loop.plant,
                        [&] { loop.sensor.check_channels(loop.plant->num_outputs()); });
  check_plant_metrics(*loop.plant);
}

Schedule schedule_of(const ClosedLoop& loop, const RunSettings& s) {
  if (!(s.t_end_s > s.t0_s))
    throw ParamError("run", "t_end_s", fmt::format("{}", s.t_end_s),
                     fmt::format("must be > t0_s = {} s", s.t0_s));
  const double h = s.step_s, tc = loop.controller_slot.sample_period_s;
  Schedule g;
  g.steps = multiple_of_step(s.t_end_s - s.t0_s, h, "run", "t_end_s - t0_s");
  if (!(s.t_eval_start_s >= s.t0_s && s.t_eval_start_s < s.t_end_s))
    throw ParamError("run", "t_eval_start_s", fmt::format("{}", s.t_eval_start_s),
                     fmt::format("must be in [t0_s, t_end_s) = [{}, {}) s", s.t0_s, s.t_end_s));
  ControllerSlotParams::schema().validate(loop.controller_slot);
  g.ctrl_every = tc > 0.0 ? multiple_of_step(tc, h, "controller", "sample_period_s") : 1;
  for (int c = 0; c < loop.plant->num_outputs(); ++c) {
    const double ts = loop.sensor.sample_period_s(c), tn = loop.sensor.noise_period_s(c);
    ChannelClock clock;
    clock.every = ts > 0.0 ? multiple_of_step(ts, h, "sensor", "sample_period_s") : 1;
    clock.noise_every = tn > 0.0 ? multiple_of_step(tn, h, "sensor", "noise_period_s") : 0;
    clock.to_noise = clock.noise_every;
    clock.draw = loop.sensor.noise_draw(c);
    g.sensor.push_back(clock);
  }
  g.decimation = s.record_period_s > 0.0
                     ? multiple_of_step(s.record_period_s, h, "run", "record_period_s")
                     : s.decimation;
  return g;
}

}  // namespace vsclab::detail
