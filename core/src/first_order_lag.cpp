#include "vsclab/core/filters/first_order_lag.h"

#include "vsclab/core/catalog.h"
#include "vsclab/core/coefficients.h"

namespace vsclab {

const ParamSchema<FirstOrderLagParams>& FirstOrderLagParams::schema() {
  static const auto s =
      ParamSchema<FirstOrderLagParams>(FirstOrderLag::kName)
          .real("tau_s", &FirstOrderLagParams::tau_s, "s", Range::positive(), "time constant tau")
          .real("gain", &FirstOrderLagParams::gain, "", Range::any(), "DC gain K")
          .real("initial_output", &FirstOrderLagParams::initial_output, "output unit", Range::any(),
                "output at t0");
  return s;
}

FirstOrderLag::Coefficients<double> FirstOrderLag::coefficients_of(const Params& p) {
  Params::schema().validate(p);
  return by_name(at<kGain>(p.gain), at<kInvTau>(1.0 / p.tau_s));
}

FirstOrderLag::FirstOrderLag(const Params& p) : Base(kName, 1, 1, 1, false), p_(p) {
  set_coefficients(coefficients_of(p_));
}

namespace builtin {
void register_first_order_lag(Catalog& c) {
  add_component<FirstOrderLag>(c.filters, "first-order lag K/(tau s + 1) (pre-filter, eq. 19)");
}
}  // namespace builtin
}  // namespace vsclab
