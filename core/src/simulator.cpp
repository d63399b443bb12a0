#include "vsclab/core/simulator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "case_run.h"
#include "fixed_steppers.h"
#include "recorder.h"
#include "simulator_impl.h"
#include "step_loop.h"
#include "vsclab/core/error.h"
#include "vsclab/core/metrics_accumulator.h"

namespace vsclab {

void Simulator::Impl::fill_reference(double t, detail::Workspace& w) const {
  if (loop.reference.size() == 1) {
    const SourceValue v = loop.reference[0]->evaluate(t);
    const double r[3] = {v.value, v.d1, v.d2};
    for (int i = 0; i < ny; ++i) w.ref[static_cast<std::size_t>(i)] = r[i];
    return;
  }
  for (int i = 0; i < ny; ++i)
    w.ref[static_cast<std::size_t>(i)] =
        loop.reference[static_cast<std::size_t>(i)]->evaluate(t).value;
}

void Simulator::Impl::sense(double t, detail::Workspace& w) const {
  const auto& d = loop.output_disturbance;
  for (std::size_t c = 0; c < w.y_true.size(); ++c) {
    w.d_out[c] = d[d.size() == 1 ? 0 : c]->evaluate(t).value;
    w.y_sensed[c] = w.y_true[c] + w.d_out[c];
  }
}

void Simulator::Impl::controller_inputs(double t, detail::Workspace& w) const {
  sliding_variable(w.y_meas, w, w.sigma);
  for (const ScheduledGain& g : schedules) {  // gain_schedule.h: evaluated at the sample, held
    const double on = schedule_signal_value(*loop.plant, g.signal, t, w.ref[0]);
    w.gains[g.gain] = loop.controller_schedules[g.schedule].at(on);
  }
}

void Simulator::Impl::sample_controller(std::int64_t k, double t, double* x,
                                        detail::Workspace& w) const {
  const Controller& controller = *loop.controller;
  const int nc = controller.num_states(), off_c = chain->controller_offset();
  controller_inputs(t, w);
  // A law on the measurement reads its first num_inputs() channels; a law on σ sees them all.
  const auto n_read = static_cast<std::size_t>(
      controller.input() == ControllerInput::Measurement ? controller.num_inputs() : ny);
  const ControllerSample cs{t,
                            s.step_s * static_cast<double>(grid.ctrl_every),
                            ConstSpan(w.y_meas).first(n_read),
                            ConstSpan(w.ref).first(n_read),
                            w.sigma,
                            w.gains};
  if (k == 0) controller.reset(cs, w.memory, Span(x + off_c, nc));
  controller.sample(cs, w.memory, ConstSpan(x + off_c, nc), w.cmd);
}

/// One case's steps for step_loop (step_loop.h), with the scalar stepper.
struct Simulator::Impl::Steps {
  const Impl& m;
  detail::CaseRun& c;
  detail::Workspace& w;
  detail::StateStepper& stepper;
  double* x;
  SignalSink* sink;
  const std::atomic<bool>* cancel;
  bool feedthrough;

  void begin(std::int64_t k, double t) {
    c.fill_reference(t);
    // The output with the command held from the last sample: what the sensor measures now.
    // Without feedthrough it does not read the plant input, which first_stage() sets.
    if (feedthrough) m.chain->forward(t, x, w);
    m.chain->plant_output(t, x, w);
    c.measure_and_sample(k, t, x);
  }
  void first_stage(double t) {
    stepper.prepare(t);                               // the chain with the new command
    if (feedthrough) m.chain->plant_output(t, x, w);  // the output with the new command
  }
  bool account(std::int64_t k, double t, bool last) {
    c.account(k, t, x);
    if (sink && (k % m.grid.decimation == 0 || last)) {
      m.recorder->fill_row(t, x, w);
      sink->row(w.row);
    }
    return last || !c.interrupted(k, t, cancel);
  }
  bool step(std::int64_t k, double t, double h) {
    if (stepper.step(t, h)) m.fail_diverged(x, t, k, c.result());
    return c.result().ok;
  }
};

RunResult Simulator::Impl::run(SignalSink* sink, const std::atomic<bool>* cancel) const {
  detail::CaseRun c(*this);
  detail::Workspace& w = c.workspace();
  const auto stepper_state = detail::make_state_stepper(stepper, *chain, w, s.divergence_limit);
  detail::StateStepper& step = *stepper_state;
  double* x = step.state();
  chain->initial_state(x);
  if (sink) sink->begin(recorder->columns());
  Steps steps{*this, c, w, step, x, sink, cancel, loop.plant->direct_feedthrough()};
  detail::step_loop(steps, s.t0_s, s.step_s, grid.steps);
  if (sink) {
    if (c.result().interrupted)
      sink->abort();
    else
      sink->end();
  }
  return c.finish();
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

void Simulator::Impl::resolve_schedules() {
  const Controller& law = *loop.controller;
  const std::vector<SchedulableParameter> gains = law.schedulable_parameters();
  const std::vector<PlantOutput> plant_signals = loop.plant->scheduling_signals();
  const auto allowed_signals = [&] {
    std::string out = fmt::format("{}, {}", kScheduleOnTime, kScheduleOnReference);
    for (const PlantOutput& p : plant_signals)
      out += fmt::format(", {} [{}] (the plant's {})", p.name, p.unit, p.doc);
    return out;
  };
  const auto allowed_gains = [&] {
    std::string out;
    for (const SchedulableParameter& g : gains) out += (out.empty() ? "" : ", ") + g.name;
    return out.empty() ? std::string("none") : out;
  };
  for (const SchedulableParameter& g : gains) gains0.push_back(g.value);
  for (std::size_t i = 0; i < loop.controller_schedules.size(); ++i) {
    const GainSchedule& sc = loop.controller_schedules[i];
    const std::string what =
        fmt::format("controller ({}): the schedule of {}", law.type_name(), sc.parameter);
    if (const std::string p = sc.problem(); !p.empty())
      throw ConfigError(fmt::format("{}: {}", what, p));
    ScheduledGain r{i, 0, 0};
    const auto g = std::find_if(gains.begin(), gains.end(), [&](const SchedulableParameter& x) {
      return x.name == sc.parameter;
    });
    if (g == gains.end())
      throw ConfigError(fmt::format("{}: this law's parameters that may follow a schedule: {}",
                                    what, allowed_gains()));
    r.gain = static_cast<std::size_t>(g - gains.begin());
    for (const ScheduledGain& other : schedules)
      if (other.gain == r.gain) throw ConfigError(fmt::format("{}: given twice", what));
    const std::optional<int> signal = schedule_signal(*loop.plant, sc.signal);
    if (!signal)
      throw ConfigError(fmt::format("{}: unknown signal \"{}\"; the signals of this loop: {}", what,
                                    sc.signal, allowed_signals()));
    r.signal = *signal;
    schedules.push_back(r);
  }
}

double Simulator::Impl::default_reach_band() const {
  const double r0 =
      loop.reference.empty() ? s.reference : loop.reference[0]->evaluate(s.t0_s).value;
  return r0 != 0.0 ? 0.02 * std::fabs(r0) : 1e-3;
}

Simulator::Simulator(ClosedLoop loop, RunSettings settings) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  RunSettings::schema().validate(settings);
  detail::check_loop(loop);
  m.grid = detail::schedule_of(loop, settings);
  m.stepper = detail::stepper_kind(settings.stepper);
  m.loop = std::move(loop);
  m.s = settings;
  m.reach_band = m.s.reach_band > 0.0 ? m.s.reach_band : m.default_reach_band();
  m.ny = m.loop.plant->num_outputs();
  m.plant_metrics = m.loop.plant->metrics();
  m.plant_signals = m.loop.plant->metric_signal_names().size();
  m.chain = std::make_unique<detail::Chain>(m.loop);
  m.recorder = std::make_unique<detail::Recorder>(m.loop, m.s);
  m.resolve_schedules();
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;

const ClosedLoop& Simulator::loop() const { return impl_->loop; }
const RunSettings& Simulator::settings() const { return impl_->s; }
int Simulator::num_states() const { return impl_->chain->num_states(); }
std::int64_t Simulator::num_steps() const { return impl_->grid.steps; }
double Simulator::reach_band() const { return impl_->reach_band; }
std::vector<std::string> Simulator::signal_names() const { return impl_->recorder->columns(); }

std::vector<MetricDescription> Simulator::metric_descriptions() const {
  std::vector<MetricDescription> out;
  for (const MetricInfo& m : metric_infos()) out.push_back({m.name, m.unit, m.doc, m.better});
  for (const PlantMetric& m : impl_->plant_metrics)
    out.push_back({m.name, m.unit, m.doc, m.better});
  return out;
}

RunResult Simulator::run(SignalSink* sink, const std::atomic<bool>* cancel) const {
  return impl_->run(sink, cancel);
}

}  // namespace vsclab
