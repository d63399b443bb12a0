// The twisting controller's parameters, lane sample and registration (the law: twisting.h).
// VSCLAB_PLUGIN makes this file a run-time plug-in as well.

#include "twisting.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/plugin.h"  // add_component and the plug-in entry point

namespace example {

const vsclab::ParamSchema<TwistingParams>& TwistingParams::schema() {
  using P = TwistingParams;
  static const auto s =
      vsclab::ParamSchema<P>(Twisting::kName)
          .real("r1", &P::r1, "command unit", vsclab::Range::positive(), "gain on sgn(sigma)")
          .real("r2", &P::r2, "command unit", vsclab::Range::positive(), "gain on sgn(dsigma/dt)")
          .rule("r2 < r1", {"r2", "r1"}, [](const P& p) { return p.r2 < p.r1; });
  return s;
}

std::unique_ptr<const vsclab::LaneController> Twisting::do_make_lanes(
    std::span<const vsclab::Controller* const> lanes, vsclab::LaneArch arch) const {
  // Instantiated for each instruction set by vsclab_lane_components (CMakeLists.txt).
  return vsclab::lane_sample_of<Twisting>(lanes, arch);
}

/// Adds the example's components to a catalog (called directly when linked, or by the plug-in
/// entry point below when loaded with `vsclab --plugin`).
void register_twisting(vsclab::Catalog& catalog) {
  vsclab::add_component<Twisting>(
      catalog.controllers, "twisting algorithm v = -r1 sgn(e) - r2 sgn(de/dt) (example plug-in)");
}

}  // namespace example

VSCLAB_PLUGIN(example::register_twisting)
