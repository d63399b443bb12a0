#include "vsclab/core/sources/constant_source.h"

#include "vsclab/core/catalog.h"

namespace vsclab {

const ParamSchema<ConstantSourceParams>& ConstantSourceParams::schema() {
  using P = ConstantSourceParams;
  static const auto s = ParamSchema<P>(ConstantSource::kName)
                            .real("value", &P::value, "signal unit", Range::any(), "r = value");
  return s;
}

ConstantSource::Coefficients<double> ConstantSource::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kValue>(p.value));
}

ConstantSource::ConstantSource(const Params& p) : FusedSource(kName, 2), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_constant_source(Catalog& c) {
  add_component<ConstantSource>(c.sources, "constant r = value");
}
}  // namespace builtin
}  // namespace vsclab
