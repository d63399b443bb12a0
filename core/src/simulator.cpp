#include "vsclab/core/simulator.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "chain.h"
#include "fixed_steppers.h"
#include "metrics_accumulator.h"
#include "recorder.h"
#include "vsclab/core/error.h"

namespace vsclab {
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

/// Throws unless the sizes agree along the loop: controller outputs = inputs of filter 1, …,
/// actuator outputs = plant inputs, plant outputs = controller inputs.
void check_sizes(const ClosedLoop& loop) {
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
  feed(loop.controller->num_inputs(), loop.controller->num_outputs(),
       fmt::format("the controller ({})", loop.controller->type_name()));
}

/// How many steps each sampled element waits: the time grid of one run.
struct Schedule {
  std::int64_t steps = 0, ctrl_every = 1, sensor_every = 1, noise_every = 0, decimation = 1;
};

Schedule schedule_of(const ClosedLoop& loop, const RunSettings& s) {
  if (!(s.t_end_s > s.t0_s))
    throw ParamError("run", "t_end_s", fmt::format("{}", s.t_end_s),
                     fmt::format("must be > t0_s = {} s", s.t0_s));
  const double h = s.step_s, tc = loop.controller_slot.sample_period_s;
  const double ts = loop.sensor.sample_period_s(), tn = loop.sensor.noise_period_s();
  Schedule g;
  g.steps = multiple_of_step(s.t_end_s - s.t0_s, h, "run", "t_end_s - t0_s");
  if (!(s.t_eval_start_s >= s.t0_s && s.t_eval_start_s < s.t_end_s))
    throw ParamError("run", "t_eval_start_s", fmt::format("{}", s.t_eval_start_s),
                     fmt::format("must be in [t0_s, t_end_s) = [{}, {}) s", s.t0_s, s.t_end_s));
  ControllerSlotParams::schema().validate(loop.controller_slot);
  g.ctrl_every = tc > 0.0 ? multiple_of_step(tc, h, "controller", "sample_period_s") : 1;
  g.sensor_every = ts > 0.0 ? multiple_of_step(ts, h, "sensor", "sample_period_s") : 1;
  g.noise_every = tn > 0.0 ? multiple_of_step(tn, h, "sensor", "noise_period_s") : 0;
  g.decimation = s.record_period_s > 0.0
                     ? multiple_of_step(s.record_period_s, h, "run", "record_period_s")
                     : s.decimation;
  return g;
}

}  // namespace

struct Simulator::Impl {
  ClosedLoop loop;
  RunSettings s;
  Schedule grid;
  double reach_band = 0.0;
  detail::StepperKind stepper = detail::StepperKind::Rk4;
  std::unique_ptr<detail::Chain> chain;  ///< views of `loop`'s blocks: built after loop is set
  std::unique_ptr<detail::Recorder> recorder;

  RunResult run(SignalSink* sink, const std::atomic<bool>* cancel) const;
  /// The end of a run whose step from t produced a NaN or a state beyond divergence_limit.
  void fail_diverged(const double* x, double t, std::int64_t k, RunResult& res) const;
};

RunResult Simulator::Impl::run(SignalSink* sink, const std::atomic<bool>* cancel) const {
  detail::Workspace w;
  chain->init_workspace(w, s.reference, recorder->columns().size(), recorder->num_aux());
  const auto stepper_state = detail::make_state_stepper(stepper, *chain, w, s.divergence_limit);
  detail::StateStepper& step = *stepper_state;
  double* x = step.state();
  chain->initial_state(x);
  const Plant& plant = *loop.plant;
  const Controller& controller = *loop.controller;
  const int np = plant.num_states(), nc = controller.num_states(),
            off_c = chain->controller_offset();

  const std::vector<std::string> plant_aux = plant.aux_names();
  std::vector<double> aux_values(plant_aux.size());
  detail::MetricsAccumulator acc(s, reach_band, plant_aux);
  RunResult res;
  if (sink) sink->begin(recorder->columns());
  const double h = s.step_s;
  const bool feedthrough = plant.direct_feedthrough();
  // Countdowns to the next sensor and controller samples, and the noise sample number
  // (k / noise_every, or k / sensor_every), kept without a division per step.
  std::int64_t to_sensor = 0, to_ctrl = 0, to_noise = grid.noise_every, noise_j = 0, sensor_j = 0;
  for (std::int64_t k = 0;; ++k) {
    const double t = s.t0_s + static_cast<double>(k) * h;
    const bool sample_sensor = to_sensor-- == 0, sample_ctrl = to_ctrl-- == 0;
    if (sample_sensor) to_sensor = grid.sensor_every - 1;
    if (sample_ctrl) to_ctrl = grid.ctrl_every - 1;
    if (grid.noise_every > 0 && k > 0 && --to_noise == 0) to_noise = grid.noise_every, ++noise_j;
    // Without feedthrough y(t_k) does not read the plant input, and step.prepare() below
    // evaluates the chain with the command of this step: once per step.
    if (feedthrough) chain->forward(t, x, w);
    chain->plant_output(t, x, w);
    if (sample_sensor) {
      const auto j = static_cast<std::uint64_t>(grid.noise_every > 0 ? noise_j : sensor_j);
      loop.sensor.measure(j, w.y_true, w.y_meas);
      ++sensor_j;
    }
    if (sample_ctrl) {
      const ControllerSample cs{t, h * static_cast<double>(grid.ctrl_every), w.y_meas, w.ref};
      if (k == 0) controller.reset(cs, w.memory, Span(x + off_c, nc));
      controller.sample(cs, w.memory, ConstSpan(x + off_c, nc), w.cmd);
    }
    step.prepare(t);
    const bool lost = plant.contact_lost(t, ConstSpan(x, np));
    if (acc.add(t, w.ref[0], w.y_true[0], w.cmd[0], w.plant_in[0], lost,
                loop.saturation.active(w.act_out[0]))) {
      plant.aux(t, ConstSpan(x, np), w.plant_in, aux_values);
      acc.store_aux(aux_values);
    }
    if (sink && (k % grid.decimation == 0 || k == grid.steps)) {
      recorder->fill_row(t, x, w);
      sink->row(w.row);
    }
    res.t_stop_s = t;
    res.steps = k;
    if (k == grid.steps) break;
    if (cancel && (k & 1023) == 0 && cancel->load(std::memory_order_relaxed)) {
      res.ok = false;
      res.interrupted = true;
      res.reason = fmt::format("interrupted at t = {} s", t);
      break;
    }
    if (step.step(t, h)) fail_diverged(x, t, k, res);
    if (!res.ok) break;
  }
  if (sink) {
    if (res.interrupted)
      sink->abort();
    else
      sink->end();
  }
  res.metrics = acc.finish();
  return res;
}

void Simulator::Impl::fail_diverged(const double* x, double t, std::int64_t k,
                                    RunResult& res) const {
  for (int i = 0; i < chain->num_states(); ++i) {
    if (std::isfinite(x[i]) && std::fabs(x[i]) <= s.divergence_limit) continue;
    const std::string value = std::isfinite(x[i]) ? fmt::format("{} (beyond divergence_limit = {})",
                                                                x[i], s.divergence_limit)
                                                  : fmt::format("{}", x[i]);
    res.ok = false;
    res.reason = fmt::format("{} became {} in the step from t = {} s to t = {} s (state index {})",
                             chain->describe_state(i), value, t, t + s.step_s, i);
    res.t_stop_s = t + s.step_s;
    res.steps = k + 1;
    return;
  }
}

Simulator::Simulator(ClosedLoop loop, RunSettings settings) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  RunSettings::schema().validate(settings);
  check_sizes(loop);
  m.grid = schedule_of(loop, settings);
  const auto& s = settings;
  m.reach_band = s.reach_band > 0.0 ? s.reach_band
                                    : (s.reference != 0.0 ? 0.02 * std::fabs(s.reference) : 1e-3);
  m.stepper = detail::stepper_kind(s.stepper);
  m.loop = std::move(loop);
  m.s = settings;
  m.chain = std::make_unique<detail::Chain>(m.loop);
  m.recorder = std::make_unique<detail::Recorder>(m.loop, m.s);
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;

const ClosedLoop& Simulator::loop() const { return impl_->loop; }
const RunSettings& Simulator::settings() const { return impl_->s; }
int Simulator::num_states() const { return impl_->chain->num_states(); }
std::int64_t Simulator::num_steps() const { return impl_->grid.steps; }
double Simulator::reach_band() const { return impl_->reach_band; }
std::vector<std::string> Simulator::signal_names() const { return impl_->recorder->columns(); }

RunResult Simulator::run(SignalSink* sink, const std::atomic<bool>* cancel) const {
  return impl_->run(sink, cancel);
}

}  // namespace vsclab
