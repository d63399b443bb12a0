#include "driven_plant.h"

namespace vsclab::test {

DrivenPlant::DrivenPlant(double gain) : Base("driven", kStates, kInputs, kOutputs, false) {
  set_coefficients(by_name(at<kGain>(gain)));
}

}  // namespace vsclab::test
