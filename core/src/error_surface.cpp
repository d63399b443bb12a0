#include "vsclab/core/surfaces/error_surface.h"

#include <fmt/format.h>

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<ErrorSurfaceParams>& ErrorSurfaceParams::schema() {
  using P = ErrorSurfaceParams;
  static const auto s = ParamSchema<P>(ErrorSurface::kName)
                            .integer("channel", &P::channel, "-", Range::non_negative(),
                                     "the measured channel c of sigma = y_m,c - r_c");
  return s;
}

ErrorSurface::Coefficients<double> ErrorSurface::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return {};
}

ErrorSurface::ErrorSurface(const Params& p)
    : Surface(kName, 1), p_(p), c_(static_cast<std::size_t>(p.channel)) {
  set_coefficients(coefficients_of(p_));
}

std::unique_ptr<const LaneSurface> ErrorSurface::do_make_lanes(
    std::span<const Surface* const> lanes, int num_measured, LaneArch arch) const {
  return lanes_of_type<ErrorSurface>(
      lanes, num_measured, arch,
      [](const ErrorSurface& a, const ErrorSurface& b) { return a.c_ == b.c_; });
}

void ErrorSurface::do_check_channels(int num_measured) const {
  if (p_.channel >= num_measured)
    throw ParamError(kName, "channel", fmt::format("{}", p_.channel),
                     fmt::format("must be < {}, the number of measured channels", num_measured));
}

namespace builtin {
void register_error_surface(Catalog& c) {
  add_component<ErrorSurface>(c.surfaces, "sigma = y_m,c - r_c: the error of one channel");
}
}  // namespace builtin
}  // namespace vsclab
