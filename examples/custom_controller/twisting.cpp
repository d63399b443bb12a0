// The twisting controller's parameters, lane sample and registration (the law: twisting.h).
// VSCLAB_PLUGIN makes this file a run-time plug-in as well.

#include "twisting.h"

#include <vector>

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
    [[maybe_unused]] std::span<const vsclab::Controller* const> lanes,
    [[maybe_unused]] vsclab::LaneArch arch) const {
#if VSCLAB_HAVE_LANES  // lanes_avx2.cpp and lanes_avx512.cpp are compiled only then
  std::vector<const Twisting*> typed;
  for (const vsclab::Controller* c : lanes) {
    const auto* law = dynamic_cast<const Twisting*>(c);
    if (!law) return nullptr;
    typed.push_back(law);
  }
  const std::span<const Twisting* const> all(typed);
  if (arch == vsclab::LaneArch::Avx2)
    return vsclab::make_lane_controller<Twisting, vsclab::LaneArch::Avx2>(all);
  if (arch == vsclab::LaneArch::Avx512)
    return vsclab::make_lane_controller<Twisting, vsclab::LaneArch::Avx512>(all);
#endif
  return nullptr;
}

/// Adds the example's components to a catalog (called directly when linked, or by the plug-in
/// entry point below when loaded with `vsclab --plugin`).
void register_twisting(vsclab::Catalog& catalog) {
  vsclab::add_component<Twisting>(
      catalog.controllers, "twisting algorithm v = -r1 sgn(e) - r2 sgn(de/dt) (example plug-in)");
}

}  // namespace example

VSCLAB_PLUGIN(example::register_twisting)
