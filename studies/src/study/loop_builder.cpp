#include "vsclab/studies/loop_builder.h"

#include <fmt/format.h>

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

}  // namespace

ClosedLoop build_loop(const RunConfig& rc, const Catalog& catalog) {
  ClosedLoop loop;
  loop.plant = build_part(rc, rc.plant, "plant", rc.plant.type,
                          [&] { return catalog.plants.create(rc.plant.type, rc.plant.params); });
  loop.actuator = build_part(rc, rc.actuator, "actuator", rc.actuator.type, [&] {
    return catalog.actuators.create(rc.actuator.type, rc.actuator.params);
  });
  for (std::size_t i = 0; i < rc.filters.size(); ++i) {
    const ComponentConfig& f = rc.filters[i];
    loop.filters.push_back(build_part(rc, f, fmt::format("filters[{}]", i + 1), f.type,
                                      [&] { return catalog.filters.create(f.type, f.params); }));
  }
  loop.controller = build_part(rc, rc.controller, "controller", rc.controller.type, [&] {
    return catalog.controllers.create(rc.controller.type, rc.controller.params);
  });
  loop.controller_slot = rc.controller_slot;
  if (!rc.surface.type.empty())
    loop.surface = build_part(rc, rc.surface, "controller.surface", rc.surface.type, [&] {
      return catalog.surfaces.create(rc.surface.type, rc.surface.params);
    });
  loop.reference = build_sources(rc, rc.reference, catalog);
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
