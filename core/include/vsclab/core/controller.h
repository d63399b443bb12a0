#pragma once
/// \file controller.h
/// A sampled control law. The simulator calls `sample()` every `sample_period_s` (an integer
/// multiple of the integration step) and holds the returned command (zero-order hold) until the
/// next sample; a discontinuous law therefore never sits inside the integrator's right-hand side.
///
/// The controller object is immutable. Everything that evolves is state the simulator owns:
///  - `memory` (size memory_size()): discrete state updated in place at each sample, e.g. the
///    last extremum of the 2-VSC, the integral of a PI;
///  - continuous states (size num_states()): integrated with the plant between samples, with the
///    measurement and the command held, e.g. a high-gain observer.

#include <cassert>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsclab/core/describing_function.h"
#include "vsclab/core/lanes.h"
#include "vsclab/core/span.h"

namespace vsclab {

/// What a controller sees at a sample instant.
struct ControllerSample {
  double t = 0.0;         ///< sample time [s]
  double period_s = 0.0;  ///< sample period [s]
  ConstSpan measured;     ///< measured outputs (the sensor's), one per plant output
  ConstSpan reference;    ///< the reference, one entry per measured channel
  ConstSpan sigma;        ///< the slot's sliding variable σ = S(measured, reference) (surface.h)
  /// The values now of the law's schedulable parameters (schedulable_parameters(), in that
  /// order) when the loop schedules one of them (gain_schedule.h); empty otherwise: the law
  /// then uses its own.
  ConstSpan gains{};
};

/// A parameter a law lets follow a gain schedule during a run, with the law's own value.
struct SchedulableParameter {
  std::string name;  ///< the parameter's key in the law's schema ("V")
  double value;      ///< the value the law was built with
};

/// What a law reads: the measurement (its first num_inputs() channels, and the reference of
/// those channels), or the sliding variable of its slot (σ, of size num_inputs()).
enum class ControllerInput { Measurement, SlidingVariable };

class Controller {
 public:
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  virtual ~Controller();

  const std::string& type_name() const { return type_name_; }
  int num_inputs() const { return num_inputs_; }
  int num_outputs() const { return num_outputs_; }
  int memory_size() const { return memory_size_; }
  int num_states() const { return num_states_; }
  /// Whether the law acts on the measurement or on σ (a slot's `surface` needs the latter).
  ControllerInput input() const { return input_; }

  /// Initialises memory and continuous states from the first sample (e.g. e_M = e(0)).
  void reset(const ControllerSample& first, Span memory, Span x) const {
    assert(static_cast<int>(memory.size()) == memory_size_ &&
           static_cast<int>(x.size()) == num_states_);
    do_reset(first, memory, x);
  }
  /// Computes the command `u` (size num_outputs()) and updates `memory` in place.
  void sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const {
    assert(static_cast<int>(memory.size()) == memory_size_ &&
           static_cast<int>(x.size()) == num_states_);
    assert(static_cast<int>(u.size()) == num_outputs_);
    assert(
        static_cast<int>((input_ == ControllerInput::Measurement ? s.measured : s.sigma).size()) ==
        num_inputs_);
    do_sample(s, memory, x, u);
  }
  /// Time derivative of the continuous states, with the held measurement and command.
  void derivatives(double t, ConstSpan x, ConstSpan measured, ConstSpan reference, ConstSpan u,
                   Span dx) const {
    assert(static_cast<int>(x.size()) == num_states_ && static_cast<int>(dx.size()) == num_states_);
    do_derivatives(t, x, measured, reference, u, dx);
  }
  /// The parameters that may follow a gain schedule during a run (gain_schedule.h): the law
  /// reads their current values from ControllerSample::gains when it is not empty. Default:
  /// none (a schedule on such a law is refused).
  virtual std::vector<SchedulableParameter> schedulable_parameters() const { return {}; }
  /// The sample of `lanes` — W laws of this one's type, this one among them — side by side for
  /// the ensemble (lanes.h), or null when the type has no lane path for `arch` or the lanes
  /// cannot share one. Default: null (each lane's law is sampled on its own).
  std::unique_ptr<const LaneController> make_lanes(std::span<const Controller* const> lanes,
                                                   LaneArch arch) const {
    return do_make_lanes(lanes, arch);
  }
  virtual std::vector<std::string> memory_names() const;
  virtual std::vector<std::string> state_names() const;
  /// The law's describing function N(a, ω) (describing_function.h), for the frequency-domain
  /// analysis of its chattering; none (the default) for a law that declares none. Built from
  /// the parameters alone: it reads no state and may be called at any time.
  std::optional<DescribingFunction> describing_function() const { return do_describing_function(); }

 protected:
  /// `num_inputs`: the measured channels it reads (Measurement) or the size of σ (SlidingVariable).
  Controller(std::string type_name, int num_inputs, int num_outputs, int memory_size,
             int num_states, ControllerInput input = ControllerInput::Measurement);

 private:
  virtual void do_reset(const ControllerSample& first, Span memory, Span x) const = 0;
  virtual void do_sample(const ControllerSample& s, Span memory, ConstSpan x, Span u) const = 0;
  virtual void do_derivatives(double, ConstSpan, ConstSpan, ConstSpan, ConstSpan, Span dx) const;
  virtual std::optional<DescribingFunction> do_describing_function() const { return std::nullopt; }
  virtual std::unique_ptr<const LaneController> do_make_lanes(std::span<const Controller* const>,
                                                              LaneArch) const {
    return nullptr;
  }

  std::string type_name_;
  int num_inputs_, num_outputs_, memory_size_, num_states_;
  ControllerInput input_;
};

/// What a law type C with a lane sample (C::kLanes, C::sample_t; lanes.h) returns from
/// do_make_lanes: the lane sample of `lanes` when every one is a C and this vsclab has the lane
/// path, else null. The library that defines C compiles its lane units (vsclab_lane_components,
/// where make_lane_controller<C, Arch> is instantiated).
template <class C>
std::unique_ptr<const LaneController> lane_sample_of(
    [[maybe_unused]] std::span<const Controller* const> lanes, [[maybe_unused]] LaneArch arch) {
#if VSCLAB_HAVE_LANES
  std::vector<const C*> typed;
  for (const Controller* c : lanes) {
    const auto* law = dynamic_cast<const C*>(c);
    if (!law) return nullptr;
    typed.push_back(law);
  }
  const std::span<const C* const> all(typed);
  if (arch == LaneArch::Avx2) return make_lane_controller<C, LaneArch::Avx2>(all);
  if (arch == LaneArch::Avx512) return make_lane_controller<C, LaneArch::Avx512>(all);
#endif
  return nullptr;
}

}  // namespace vsclab
