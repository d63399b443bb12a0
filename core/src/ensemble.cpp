#include "vsclab/core/ensemble.h"

#include <algorithm>
#include <limits>

#include "case_run.h"
#include "chain.h"
#include "ensemble_setup.h"
#include "vsclab/core/closed_loop.h"
#include "vsclab/core/sources/constant_source.h"

namespace vsclab {
namespace {

/// The same type and sizes, and lanes of one pass (a choice such as the pantograph's contact
/// model the same).
bool same_block(const ContinuousBlock& a, const ContinuousBlock& b) {
  return a.type_name() == b.type_name() && a.num_states() == b.num_states() &&
         a.num_inputs() == b.num_inputs() && a.num_outputs() == b.num_outputs() &&
         a.lanes_compatible_with(b);
}

/// Whether two cases' metrics may be accumulated on lanes (BasicMetricsAccumulator: the lanes
/// share every setting that the accumulator reads but the reaching and exceedance bands, and
/// the plant's metrics, signals and aux names).
bool same_metrics(const Simulator& a, const Simulator& b) {
  const RunSettings &sa = a.settings(), &sb = b.settings();
  if (sa.t_eval_start_s != sb.t_eval_start_s || sa.t_end_s != sb.t_end_s ||
      sa.reach_from_s != sb.reach_from_s || sa.profile_window_s != sb.profile_window_s ||
      sa.chatter_min_hz != sb.chatter_min_hz)
    return false;
  const Plant &pa = *a.loop().plant, &pb = *b.loop().plant;
  const std::vector<PlantMetric> ma = pa.metrics(), mb = pb.metrics();
  const auto same = [](const PlantMetric& x, const PlantMetric& y) {
    return x.name == y.name && x.signal == y.signal && x.statistic == y.statistic;
  };
  return std::equal(ma.begin(), ma.end(), mb.begin(), mb.end(), same) &&
         pa.metric_signal_names().size() == pb.metric_signal_names().size() &&
         pa.aux_names() == pb.aux_names();
}

/// The lane evaluation of block `get(case)` over every case, or null.
template <class Get>
std::unique_ptr<const LaneBlock> lanes_of(const std::vector<const Simulator*>& cases, LaneArch arch,
                                          Get get) {
  std::vector<const ContinuousBlock*> blocks;
  for (const Simulator* c : cases) blocks.push_back(get(c->loop()));
  return blocks[0]->make_lanes(blocks, arch);
}

/// The lane sample of the cases' laws (EnsembleSetup::controller), or null.
std::unique_ptr<const LaneController> lane_law(const std::vector<const Simulator*>& cases,
                                               LaneArch arch, int& n_gains) {
  const Simulator& first = *cases[0];
  const Controller& law = *first.loop().controller;
  const bool scheduled = !detail::CaseRun::impl_of(first).schedules.empty();
  std::vector<const Controller*> laws;
  for (const Simulator* c : cases) {
    if (c->loop().controller_slot.sample_period_s != first.loop().controller_slot.sample_period_s ||
        c->loop().controller->type_name() != law.type_name() ||
        detail::CaseRun::impl_of(*c).schedules.empty() == scheduled)
      return nullptr;
    laws.push_back(c->loop().controller.get());
  }
  n_gains = scheduled ? static_cast<int>(law.schedulable_parameters().size()) : 0;
  auto lanes = law.make_lanes(laws, arch);
  // A law with continuous states needs their derivatives on the lanes too.
  if (lanes && law.num_states() != 0 && !lanes->integrates_states()) return nullptr;
  return lanes;
}

/// Whether every case's references are constant: none (RunSettings::reference) or constant
/// sources.
bool constant_references(const ClosedLoop& loop) {
  return std::all_of(loop.reference.begin(), loop.reference.end(),
                     [](const std::shared_ptr<const Source>& r) {
                       return dynamic_cast<const ConstantSource*>(r.get()) != nullptr;
                     });
}

/// EnsembleSetup::schedules and gains0 from s's cases (the laws' lane sample and n_gains set),
/// or false when the lanes' schedules differ in their parameters, signals or numbers of knots,
/// or follow a plant signal that the plant's lane evaluation does not give.
bool lane_schedules(detail::EnsembleSetup& s) {
  const std::size_t w = s.cases.size(), ng = static_cast<std::size_t>(s.n_gains);
  const auto& first = detail::CaseRun::impl_of(*s.cases[0]).schedules;
  s.gains0.assign(ng * w, 0.0);
  for (std::size_t l = 0; l < w; ++l) {
    const auto& m = detail::CaseRun::impl_of(*s.cases[l]);
    if (m.schedules.size() != first.size() || m.gains0.size() != ng) return false;
    for (std::size_t g = 0; g < ng; ++g) s.gains0[g * w + l] = m.gains0[g];
  }
  for (std::size_t j = 0; j < first.size(); ++j) {
    detail::LaneSchedule e;
    e.gain = first[j].gain;
    e.signal = first[j].signal;
    for (std::size_t l = 0; l < w; ++l) {
      const auto& g = detail::CaseRun::impl_of(*s.cases[l]).schedules[j];
      const GainSchedule& table = s.cases[l]->loop().controller_schedules.at(g.schedule);
      if (l == 0) {
        e.n = table.knots.size();
        e.knots.assign(e.n * w, 0.0);
        e.values.assign(e.n * w, 0.0);
      }
      if (g.gain != e.gain || g.signal != e.signal || table.knots.size() != e.n ||
          table.values.size() != e.n)
        return false;
      for (std::size_t i = 0; i < e.n; ++i) {
        e.knots[i * w + l] = table.knots[i];
        e.values[i * w + l] = table.values[i];
      }
    }
    std::vector<double> probe(w);
    if (e.signal >= 0 &&
        !s.plant->scheduling_signal(static_cast<std::size_t>(e.signal), s.t0, probe.data()))
      return false;
    s.schedules.push_back(std::move(e));
  }
  return true;
}

/// The lanes' surface (EnsembleSetup::surface) when every case has one of the first's type with
/// a lane path; null otherwise, and then `ok` is false when some case has a surface.
std::unique_ptr<const LaneSurface> lane_surface(const detail::EnsembleSetup& s, LaneArch arch,
                                                bool& ok) {
  std::vector<const Surface*> surfaces;
  for (const Simulator* c : s.cases) surfaces.push_back(c->loop().surface.get());
  const auto none = [](const Surface* x) { return x == nullptr; };
  ok = std::all_of(surfaces.begin(), surfaces.end(), none);
  if (ok || std::any_of(surfaces.begin(), surfaces.end(), none)) return nullptr;
  auto lanes = surfaces[0]->make_lanes(surfaces, s.n_y, arch);
  ok = lanes != nullptr;
  return lanes;
}

/// The W cases' sources of one slot (`pick`: a case's loop's source there, null where it has
/// none) as one lane evaluation, or null where a lane has none or they have no lane path of
/// one type.
template <class Pick>
std::unique_ptr<const LaneSource> lane_source(const detail::EnsembleSetup& s, LaneArch arch,
                                              Pick pick) {
  std::vector<const Source*> sources;
  for (const Simulator* c : s.cases) {
    const Source* src = pick(c->loop());
    if (!src) return nullptr;
    sources.push_back(src);
  }
  return sources[0]->make_lanes(sources, arch);
}

/// One lane evaluation per channel i < n of the cases' source lists `list(loop)` (one source
/// for every channel, or one per channel: closed_loop.h), or none when a channel has none.
template <class List>
std::vector<std::unique_ptr<const LaneSource>> lane_sources(const detail::EnsembleSetup& s,
                                                            LaneArch arch, std::size_t n,
                                                            List list) {
  std::vector<std::unique_ptr<const LaneSource>> out;
  for (std::size_t i = 0; i < n; ++i) {
    auto lanes = lane_source(s, arch, [&list, i](const ClosedLoop& loop) -> const Source* {
      const std::vector<std::shared_ptr<const Source>>& v = list(loop);
      return v.empty() ? nullptr : v[v.size() == 1 ? 0 : i].get();
    });
    if (!lanes) return {};
    out.push_back(std::move(lanes));
  }
  return out;
}

/// EnsembleSetup::refs and refs_derivatives (lane_measure and n_meas set): the lanes' reference
/// sources, where every lane has one source (its r, ṙ, r̈ on channels 0, 1, 2, as
/// Simulator::Impl::fill_reference) or one per output.
void set_lane_references(detail::EnsembleSetup& s, LaneArch arch) {
  const auto each_has = [&s](std::size_t n) {
    return std::all_of(s.cases.begin(), s.cases.end(),
                       [n](const Simulator* c) { return c->loop().reference.size() == n; });
  };
  const auto refs = [](const ClosedLoop& loop) -> const auto& { return loop.reference; };
  if (each_has(1)) {
    s.refs = lane_sources(s, arch, 1, refs);
    s.refs_derivatives = true;
  } else if (each_has(static_cast<std::size_t>(s.n_y))) {
    s.refs = lane_sources(s, arch, static_cast<std::size_t>(s.n_meas), refs);
  }
}

/// EnsembleSetup::lane_measure and what it reads (noise_free, noise_every, sensor_every,
/// ctrl_every, varying_refs, n_meas, the surface, the sensors' settings, the output
/// disturbances), for s's cases with their lane sample, metrics and sizes set.
void set_lane_measure(detail::EnsembleSetup& s, LaneArch arch) {
  bool surfaces_ok = false;
  s.surface = lane_surface(s, arch, surfaces_ok);
  // The channels measured on the lanes: a surface reads every output; a law on the default σ, or
  // on the measurement, channel 0 (no built-in law reads more: a law on several channels keeps
  // its measurement per lane).
  s.n_meas = s.surface ? s.n_y : 1;
  s.lane_measure = s.controller && s.lane_metrics && s.n_sigma == 1 && surfaces_ok &&
                   (s.n_gains == 0 || lane_schedules(s));
  s.noise_free = true;
  const auto& first = detail::CaseRun::impl_of(*s.cases[0]);
  s.ctrl_every = first.grid.ctrl_every;
  s.noise_every = first.grid.sensor.at(0).noise_every;
  s.sensor_every = first.grid.sensor.at(0).every;
  const auto w = s.cases.size(), nm = static_cast<std::size_t>(s.n_meas);
  s.quant_step.assign(nm * w, 0.0);
  s.noise_draws.assign(nm * w, {});
  for (std::size_t l = 0; l < w; ++l) {
    const Simulator* c = s.cases[l];
    const auto& m = detail::CaseRun::impl_of(*c);
    const ClosedLoop& loop = c->loop();
    s.lane_measure = s.lane_measure && m.grid.ctrl_every == s.ctrl_every;
    // Every measured channel on channel 0's clock, in every lane.
    for (std::size_t ch = 0; ch < nm; ++ch) {
      const detail::ChannelClock& clock = m.grid.sensor.at(ch);
      s.lane_measure =
          s.lane_measure && clock.every == s.sensor_every && clock.noise_every == s.noise_every;
      const std::vector<double>& q = loop.sensor.params().quantization_step;
      s.quant_step[ch * w + l] = q.size() == 1 ? q[0] : q.at(ch);
      s.noise_draws[ch * w + l] = clock.draw;
      s.quantized = s.quantized || s.quant_step[ch * w + l] > 0.0;
    }
    s.dout_lane.push_back(loop.output_disturbance.empty() ? 0.0 : 1.0);
    s.output_disturbed = s.output_disturbed || !loop.output_disturbance.empty();
    s.varying_refs = s.varying_refs || !constant_references(loop);
    s.noise_free = s.noise_free && loop.sensor.params().noise == "none";
    s.sensor_exact.push_back(loop.sensor.exact() ? 1.0 : 0.0);
  }
  if (!s.lane_measure) return;
  if (s.varying_refs) set_lane_references(s, arch);
  s.d_out = lane_sources(
      s, arch, nm, [](const ClosedLoop& loop) -> const auto& { return loop.output_disturbance; });
}

}  // namespace

bool Ensemble::compatible(const Simulator& a, const Simulator& b) {
  const ClosedLoop &la = a.loop(), &lb = b.loop();
  const RunSettings &sa = a.settings(), &sb = b.settings();
  if (sa.stepper != sb.stepper || sa.step_s != sb.step_s || sa.t0_s != sb.t0_s ||
      a.num_steps() != b.num_steps() || a.num_states() != b.num_states())
    return false;
  if (la.plant->direct_feedthrough() || lb.plant->direct_feedthrough()) return false;
  if (!same_block(*la.plant, *lb.plant) || !same_block(*la.actuator, *lb.actuator) ||
      la.filters.size() != lb.filters.size())
    return false;
  for (std::size_t i = 0; i < la.filters.size(); ++i)
    if (!same_block(*la.filters[i], *lb.filters[i])) return false;
  return la.controller->num_states() == lb.controller->num_states() &&
         la.controller->num_outputs() == lb.controller->num_outputs() &&
         la.input_disturbance.empty() == lb.input_disturbance.empty();
}

std::unique_ptr<const Ensemble> Ensemble::make(std::span<const Simulator* const> cases,
                                               LaneArch arch) {
  const auto w = static_cast<std::size_t>(lane_width(arch));
  if (arch == LaneArch::Scalar || cases.empty() || cases.size() > w) return nullptr;
  for (const Simulator* c : cases)
    if (!compatible(*cases[0], *c)) return nullptr;
  detail::EnsembleSetup s;
  s.cases.assign(cases.begin(), cases.end());
  s.real = cases.size();
  s.cases.resize(w, cases.back());
  const ClosedLoop& loop = cases[0]->loop();
  for (std::size_t i = 0; i < loop.filters.size(); ++i) {
    s.filters.push_back(
        lanes_of(s.cases, arch, [i](const ClosedLoop& l) { return l.filters[i].get(); }));
    if (!s.filters.back()) return nullptr;
  }
  s.actuator = lanes_of(s.cases, arch, [](const ClosedLoop& l) { return l.actuator.get(); });
  s.plant = lanes_of(s.cases, arch, [](const ClosedLoop& l) { return l.plant.get(); });
  if (!s.actuator || !s.plant) return nullptr;
  s.controller = lane_law(s.cases, arch, s.n_gains);
  s.n_sigma = loop.controller->num_inputs();
  s.on_measurement = loop.controller->input() == ControllerInput::Measurement;
  s.n_memory = loop.controller->memory_size();
  const auto& first = detail::CaseRun::impl_of(*cases[0]);
  s.period_s = first.s.step_s * static_cast<double>(first.grid.ctrl_every);  // as ControllerSample
  const detail::Chain chain(loop);
  s.n_states = chain.num_states();
  s.off_actuator = chain.actuator_offset();
  s.off_controller = chain.controller_offset();
  s.n_controller = loop.controller->num_states();
  for (std::size_t i = 0; i < loop.filters.size(); ++i) {
    s.off_filters.push_back(chain.filter_offset(i));
    s.filter_outputs.push_back(loop.filters[i]->num_outputs());
  }
  s.n_cmd = loop.controller->num_outputs();
  s.n_act_out = loop.actuator->num_outputs();
  s.n_plant_in = loop.plant->num_inputs();
  s.n_y = loop.plant->num_outputs();
  s.n_plant_signals = static_cast<int>(loop.plant->metric_signal_names().size());
  s.aux_names = loop.plant->aux_names();
  s.plant_metrics = loop.plant->metrics();
  s.input_disturbance = !loop.input_disturbance.empty();
  if (s.input_disturbance)
    s.d_in = lane_sources(
        s, arch, static_cast<std::size_t>(s.n_plant_in),
        [](const ClosedLoop& l) -> const auto& { return l.input_disturbance; });
  const RunSettings& rs = cases[0]->settings();
  s.stepper = detail::stepper_kind(rs.stepper);
  s.t0 = rs.t0_s;
  s.h = rs.step_s;
  s.steps = cases[0]->num_steps();
  s.lane_metrics = true;
  for (const Simulator* c : s.cases) {
    s.lane_metrics = s.lane_metrics && same_metrics(*cases[0], *c);
    s.reach_band.push_back(c->reach_band());
    s.exceed_band.push_back(c->settings().exceed_band);
    s.sat_lower.push_back(c->loop().saturation.lower());
    s.sat_upper.push_back(c->loop().saturation.upper());
    s.limit.push_back(std::min(c->settings().divergence_limit, std::numeric_limits<double>::max()));
  }
  set_lane_measure(s, arch);
#if VSCLAB_HAVE_LANES
  if (arch == LaneArch::Avx2) return detail::make_lane_ensemble<LaneArch::Avx2>(std::move(s));
  if (arch == LaneArch::Avx512) return detail::make_lane_ensemble<LaneArch::Avx512>(std::move(s));
#endif
  return nullptr;
}

}  // namespace vsclab
