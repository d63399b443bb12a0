#include "vsclab/core/closed_loop.h"

namespace vsclab {

const ParamSchema<ControllerSlotParams>& ControllerSlotParams::schema() {
  using P = ControllerSlotParams;
  static const auto s =
      ParamSchema<P>("controller")
          .real("sample_period_s", &P::sample_period_s, "s", Range::non_negative(),
                "the controller is sampled every sample_period_s and its command held in between "
                "(zero-order "
                "hold); a positive integer multiple of step_s; 0: every integration step");
  return s;
}

}  // namespace vsclab
