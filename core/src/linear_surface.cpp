#include "vsclab/core/surfaces/linear_surface.h"

#include <fmt/format.h>

#include <limits>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<LinearSurfaceParams>& LinearSurfaceParams::schema() {
  using P = LinearSurfaceParams;
  static const auto s =
      ParamSchema<P>(LinearSurface::kName)
          .reals("c", &P::c, "", Range::any(), 1, std::numeric_limits<std::size_t>::max(),
                 "coefficients c_i of sigma = sum c_i (y_m,i - r_i), one per "
                 "measured channel");
  return s;
}

LinearSurface::Coefficients<double> LinearSurface::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return p.c;
}

LinearSurface::LinearSurface(const Params& p) : Surface(kName, 1), p_(p) {
  set_coefficients(coefficients_of(p_));
}

std::unique_ptr<const LaneSurface> LinearSurface::do_make_lanes(
    std::span<const Surface* const> lanes, int num_measured, LaneArch arch) const {
  return lanes_of_type<LinearSurface>(lanes, num_measured, arch,
                                      [](const LinearSurface& a, const LinearSurface& b) {
                                        return a.p_.c.size() == b.p_.c.size();
                                      });
}

void LinearSurface::do_check_channels(int num_measured) const {
  if (static_cast<int>(p_.c.size()) != num_measured)
    throw ParamError(kName, "c", to_string(ParamValue(p_.c)),
                     fmt::format("must have one coefficient per measured channel: the plant has "
                                 "{} output(s), c has {}",
                                 num_measured, p_.c.size()));
}

namespace builtin {
void register_linear_surface(Catalog& c) {
  add_component<LinearSurface>(c.surfaces, "sigma = sum_i c_i (y_m,i - r_i), a linear surface");
}
}  // namespace builtin
}  // namespace vsclab
