#pragma once
// A test plant with a lane path whose aux signal is its input: ẋ = b u, y = x, aux = [u], u the
// plant drive (the saturated actuator output plus the input disturbance), and a metric signal
// (x) without a lane path. No built-in plant's aux reads u; this one checks that an ensemble
// which evaluates the input disturbance and the references on the lanes hands each case the
// drive that the aux values of its metrics read, and the references that its metric signals'
// σ reads (test_ensemble_laws.cpp). Its lane units are written by vsclab_lane_components
// (tests/studies/CMakeLists.txt); its constructor is out of line (driven_plant.cpp), as a lane
// block's must be (tests/core/decay_blocks.h says why).

#include <cstddef>
#include <string>
#include <vector>

#include "vsclab/core/coefficients.h"
#include "vsclab/core/fused_block.h"
#include "vsclab/core/plant.h"

namespace vsclab::test {

struct DrivenPlantCoefficientNames {
  enum : std::size_t { kGain, kCoefficients };
};

class DrivenPlant final : public FusedBlock<DrivenPlant, Plant>,
                          public LaneCoefficients<DrivenPlantCoefficientNames> {
 public:
  static constexpr std::size_t kStates = 1, kInputs = 1, kOutputs = 1;
  explicit DrivenPlant(double gain);
  std::vector<std::string> state_names() const override { return {"x"}; }
  std::vector<std::string> aux_names() const override { return {"u"}; }
  std::vector<std::string> metric_signal_names() const override { return {"x"}; }
  template <class T>
  static void calc_t(const Coefficients<T>& c, double, const T* x, const T* u, T* y, T* dx) {
    if (y) y[0] = x[0];
    if (dx) dx[0] = c[kGain] * u[0];
  }

 private:
  void do_initial_state(Span x0) const override { x0[0] = 0.0; }
  void do_aux(double, ConstSpan, ConstSpan u, Span out) const override { out[0] = u[0]; }
  void do_metric_signals(double, ConstSpan, ConstSpan y, Span out) const override { out[0] = y[0]; }
};

}  // namespace vsclab::test
