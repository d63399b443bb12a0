#pragma once
/// \file ensemble.h
/// Ensemble stepping: W cases (Simulators) of one chain stepped in lockstep, one SIMD lane per
/// case (lanes.h; W = 4 on AVX2, 8 on AVX-512F, chosen at run time). The continuous chain —
/// filters, actuator, saturation, plant — and the fixed-step integration run on the lanes. So do
/// the sampled parts — the sensor, σ, the laws' scheduled parameters and sample — and the
/// metrics, when every lane's law, sensor and references allow it (samples_on_lanes()); otherwise
/// they run per lane with each case's own objects, as in its scalar run. Every lane computes what
/// its case's Simulator::run computes, with the same operations: results are bit-identical
/// (tested).
///
/// Cases qualify together when they share the chain's shape and time grid. compatible() checks
/// the stepper, the step, the start time and the number of steps; the chain's number of states;
/// plants without direct feedthrough; the plant, the actuator and each filter of the same type
/// and sizes (type name, states, inputs, outputs); the controller's number of states and
/// outputs; and an input disturbance in both cases or in neither. A block's choice parameters
/// (e.g. the pantograph's contact model, Pantograph::lanes_compatible) are checked when make()
/// builds its lane path, which is then null. Numeric parameters, seeds, windows, bands, sensors
/// and the controller's and sensor's sample periods may differ per lane (each case keeps its own
/// clocks, case_run.h). A block type without a lane path (a plug-in that writes `calc`, a
/// transfer function of order above 16) makes its cases run in the scalar path. A lane that
/// diverges is stopped and reported as that case's failure; the others go on. An ensemble runs
/// without a signal sink (the cases of a sweep with `signals = false`).

#include <atomic>
#include <memory>
#include <span>
#include <vector>

#include "vsclab/core/lanes.h"
#include "vsclab/core/simulator.h"

namespace vsclab {

class Ensemble {
 public:
  /// Whether two cases can share an ensemble (see the file comment). Cheap; no lane path built.
  static bool compatible(const Simulator& a, const Simulator& b);

  /// The ensemble of `cases` (1 … lane_width(arch) compatible Simulators, which must outlive
  /// it) on `arch`, or null when a block has no lane path for them or arch is Scalar. Fewer
  /// cases than lanes are padded with copies of the last one, whose results are dropped.
  static std::unique_ptr<const Ensemble> make(std::span<const Simulator* const> cases,
                                              LaneArch arch);

  virtual ~Ensemble() = default;
  /// The cases' results, in the order given: each equal to cases[i]->run(nullptr, cancel).
  /// If `cancel` becomes true (checked every 1024 steps) every case stops with interrupted.
  virtual std::vector<RunResult> run(const std::atomic<bool>* cancel = nullptr) const = 0;
  virtual LaneArch arch() const = 0;
  virtual std::size_t size() const = 0;  ///< the cases, without the padding
  /// Whether, after the first step, the measurement, σ, the scheduled parameters and the laws'
  /// sample run on the lanes (one lane sample of laws on σ or on one channel, no surface or
  /// a built-in one in every lane, a sensor measuring its channels with one period in every lane,
  /// and schedules of one shape in every lane) rather than per lane.
  virtual bool samples_on_lanes() const = 0;
  /// Whether every source read inside a step is evaluated on the lanes (Source::make_lanes: every
  /// lane's source of a slot of one built-in type, or sums of such) rather than by each lane's
  /// case: the input disturbance, and with samples_on_lanes() the references that vary
  /// and the output disturbances. True for a loop without such sources.
  virtual bool sources_on_lanes() const = 0;
};

}  // namespace vsclab
