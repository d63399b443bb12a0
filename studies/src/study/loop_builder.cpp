#include "vsclab/studies/loop_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "study/key_location.h"
#include "vsclab/core/error.h"
#include "vsclab/core/sources/sum_source.h"

namespace vsclab {
namespace {

/// `run "<name>", <part> (<type>)`: the context of a component's messages.
std::string part_context(const RunConfig& rc, std::string_view part, std::string_view type) {
  return fmt::format("run \"{}\", {} ({})", rc.name, part, type);
}

/// Any other input error of a run, at the run's location.
[[noreturn]] void throw_at_run(const ConfigError& e, const RunConfig& rc) {
  throw ConfigError(
      fmt::format("{}: run \"{}\": {}", rc.settings_config.table_location, rc.name, e.what()));
}

/// `make()` builds one component of the loop from `c`; its own checks are reported where the
/// key of that component was set.
template <class Make>
auto build_part(const RunConfig& rc, const ComponentConfig& c, std::string_view part,
                std::string_view type, Make&& make) {
  try {
    return make();
  } catch (const ParamError& e) {
    loader::throw_at_key(e, c, part_context(rc, part, type));
  } catch (const ConfigError& e) {
    throw_at_run(e, rc);
  }
}

/// A source of the loop: a registered one from its parameters, a sum from its terms.
std::shared_ptr<const Source> build_source(const RunConfig& rc, const SourceConfig& s,
                                           const Catalog& catalog) {
  const ComponentConfig& c = s.component;
  if (c.type != SumSource::kName)
    return build_part(rc, c, s.part, c.type,
                      [&] { return catalog.sources.create(c.type, c.params); });
  std::vector<std::shared_ptr<const Source>> terms;
  for (const SourceConfig& t : s.terms) terms.push_back(build_source(rc, t, catalog));
  return build_part(rc, c, s.part, c.type,
                    [&] { return std::make_shared<const SumSource>(std::move(terms)); });
}

std::vector<std::shared_ptr<const Source>> build_sources(const RunConfig& rc,
                                                         const std::vector<SourceConfig>& list,
                                                         const Catalog& catalog) {
  std::vector<std::shared_ptr<const Source>> out;
  for (const SourceConfig& s : list) out.push_back(build_source(rc, s, catalog));
  return out;
}

/// The signals a run's gain schedules may follow (gain_schedule.h), as functions of time: the
/// time, the reference of channel 0 and the plant's scheduling signals.
class ScheduleSignals {
 public:
  ScheduleSignals(const RunConfig& rc, const ClosedLoop& loop)
      : rc_(rc), loop_(loop), plant_(loop.plant->scheduling_signals()) {}

  /// The value of `signal` at t; a ConfigError at `loc` for a signal the loop does not know.
  double at(const std::string& signal, double t, const std::string& loc,
            const std::string& context) const {
    return at(index(signal, loc, context), t);
  }

  /// Where `signal` first differs from its value at t0 on the run's step grid, or none.
  std::optional<double> varies(const std::string& signal, const std::string& loc,
                               const std::string& context) const {
    const RunSettings& s = rc_.settings;
    const int i = index(signal, loc, context);  // resolved once: the scan reads values only
    const double v0 = at(i, s.t0_s);
    const auto steps = static_cast<std::int64_t>(std::llround((s.t_end_s - s.t0_s) / s.step_s));
    for (std::int64_t k = 1; k <= steps; ++k) {
      const double t = s.t0_s + static_cast<double>(k) * s.step_s;
      if (at(i, t) != v0) return t;
    }
    return std::nullopt;
  }

 private:
  /// The value at t of the resolved signal `index` (schedule_signal).
  double at(int index, double t) const {
    const double reference = index != kScheduleReference ? 0.0
                             : loop_.reference.empty()   ? rc_.settings.reference
                                                         : loop_.reference[0]->evaluate(t).value;
    return schedule_signal_value(*loop_.plant, index, t, reference);
  }

  /// `signal` resolved on the loop; a ConfigError at `loc` for a signal the loop does not know.
  int index(const std::string& signal, const std::string& loc, const std::string& context) const {
    if (const std::optional<int> i = schedule_signal(*loop_.plant, signal)) return *i;
    std::string known =
        fmt::format("{} [s], {} (channel 0)", kScheduleOnTime, kScheduleOnReference);
    for (const PlantOutput& p : plant_)
      known += fmt::format(", {} [{}] ({} of the plant {})", p.name, p.unit, p.doc,
                           loop_.plant->type_name());
    throw ConfigError(
        fmt::format("{}: {}: schedule = \"{}\" is not a signal of this loop; "
                    "signals: {}",
                    loc, context, signal, known));
  }

  const RunConfig& rc_;
  const ClosedLoop& loop_;
  std::vector<PlantOutput> plant_;
};

/// `c`'s parameters with each scheduled key at its schedule's value at the start of the run.
/// A block's (`block`) schedule must follow a signal constant over the run: its coefficients
/// are fixed for a run.
ParamMap scheduled_params(const RunConfig& rc, const ComponentConfig& c, std::string_view part,
                          const ScheduleSignals& signals, bool block) {
  ParamMap out = c.params;
  const std::string context = part_context(rc, part, c.type);
  for (const auto& [key, sc] : c.schedules) {
    const std::string& loc = c.locations.at(key);
    const double v0 = signals.at(sc.signal, rc.settings.t0_s, loc, context);
    if (block)
      if (const std::optional<double> t = signals.varies(sc.signal, loc, context))
        throw ConfigError(fmt::format(
            "{}: {}: {} follows a schedule on {}, which varies during the run ({} at t = {} s, "
            "{} at t = {} s); a block's parameter may follow a schedule only on a signal "
            "constant over the run (the controller's follow theirs at every sample)",
            loc, context, key, sc.signal, v0, rc.settings.t0_s,
            signals.at(sc.signal, *t, loc, context), *t));
    out[key] = sc.at(v0);
  }
  return out;
}

/// The controller's schedules for the simulator, each refused at its key unless the law lets
/// that parameter follow a schedule.
std::vector<GainSchedule> controller_schedules(const RunConfig& rc, const Controller& law) {
  std::vector<GainSchedule> out;
  const std::vector<SchedulableParameter> allowed = law.schedulable_parameters();
  for (const auto& [key, sc] : rc.controller.schedules) {
    const std::string& name = key;  // (a structured binding is not captured before C++20's P1091)
    const bool ok = std::any_of(allowed.begin(), allowed.end(),
                                [&](const SchedulableParameter& p) { return p.name == name; });
    if (!ok) {
      std::string names;
      for (const SchedulableParameter& p : allowed) names += (names.empty() ? "" : ", ") + p.name;
      throw ConfigError(fmt::format(
          "{}: {}: {} cannot follow a schedule: the parameters of this law that can: {}",
          rc.controller.locations.at(key), part_context(rc, "controller", rc.controller.type), key,
          names.empty() ? "none" : names));
    }
    out.push_back(sc);
  }
  return out;
}

}  // namespace

ClosedLoop build_loop(const RunConfig& rc, const Catalog& catalog) {
  ClosedLoop loop;
  loop.plant = build_part(rc, rc.plant, "plant", rc.plant.type,
                          [&] { return catalog.plants.create(rc.plant.type, rc.plant.params); });
  loop.reference = build_sources(rc, rc.reference, catalog);
  const ScheduleSignals signals(rc, loop);
  // The schedules' errors name their keys: read outside build_part, which names the run.
  const ParamMap actuator = scheduled_params(rc, rc.actuator, "actuator", signals, true);
  loop.actuator = build_part(rc, rc.actuator, "actuator", rc.actuator.type,
                             [&] { return catalog.actuators.create(rc.actuator.type, actuator); });
  for (std::size_t i = 0; i < rc.filters.size(); ++i) {
    const ComponentConfig& f = rc.filters[i];
    const std::string part = fmt::format("filters[{}]", i + 1);
    const ParamMap params = scheduled_params(rc, f, part, signals, true);
    loop.filters.push_back(
        build_part(rc, f, part, f.type, [&] { return catalog.filters.create(f.type, params); }));
  }
  const ParamMap law = scheduled_params(rc, rc.controller, "controller", signals, false);
  loop.controller = build_part(rc, rc.controller, "controller", rc.controller.type,
                               [&] { return catalog.controllers.create(rc.controller.type, law); });
  loop.controller_schedules = controller_schedules(rc, *loop.controller);
  loop.controller_slot = rc.controller_slot;
  if (!rc.surface.type.empty())
    loop.surface = build_part(rc, rc.surface, "controller.surface", rc.surface.type, [&] {
      return catalog.surfaces.create(rc.surface.type, rc.surface.params);
    });
  loop.input_disturbance = build_sources(rc, rc.input_disturbance, catalog);
  loop.output_disturbance = build_sources(rc, rc.output_disturbance, catalog);
  loop.saturation = build_part(rc, rc.saturation_config, "saturation", "saturation",
                               [&] { return Saturation(rc.saturation); });
  loop.sensor =
      build_part(rc, rc.sensor_config, "sensor", "sensor", [&] { return Sensor(rc.sensor); });
  return loop;
}

Simulator build_simulator(const RunConfig& rc, const Catalog& catalog) {
  ClosedLoop loop = build_loop(rc, catalog);
  // The simulator refuses a surface for a law that acts on the measurement: said at the surface.
  const bool surface_unused =
      loop.surface && loop.controller->input() == ControllerInput::Measurement;
  try {
    return Simulator(std::move(loop), rc.settings);
  } catch (const ParamError& e) {
    // The simulator names the table of the key: the run settings, the controller slot or the
    // sensor.
    const struct {
      const std::string& component;
      const ComponentConfig& config;
      std::string part, type;
    } tables[] = {
        {RunSettings::schema().component(), rc.settings_config, "run settings", "run"},
        {ControllerSlotParams::schema().component(), rc.controller_slot_config, "controller",
         rc.controller.type},
        {SensorParams::schema().component(), rc.sensor_config, "sensor", "sensor"},
        {rc.surface.type, rc.surface, "controller.surface", rc.surface.type},
    };
    for (const auto& t : tables)
      if (t.component == e.component())
        loader::throw_at_key(e, t.config, part_context(rc, t.part, t.type));
    throw_at_run(e, rc);
  } catch (const ConfigError& e) {
    if (surface_unused)
      throw ConfigError(fmt::format("{}: {}: {}", rc.surface.table_location,
                                    part_context(rc, "controller.surface", rc.surface.type),
                                    e.what()));
    throw_at_run(e, rc);
  }
}

}  // namespace vsclab
