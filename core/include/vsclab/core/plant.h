#pragma once
/// \file plant.h
/// The controlled plant: a continuous block whose input is the applied (saturated) actuator
/// output, plus the input disturbance, and whose outputs are what the sensor measures (the
/// first one is the tracked channel of the generic metrics, metrics.h).
///
/// A plant may declare metrics of its own (metrics()): each is a statistic (metrics.h) of one
/// of its metric signals, which the simulator evaluates at every step of the evaluation window
/// (do_metric_signals). A plant declares the statistics of its own quantities this way; core
/// names none of them.

#include <optional>
#include <string>
#include <vector>

#include "vsclab/core/block.h"
#include "vsclab/core/metrics.h"

namespace vsclab {

/// One output of a plant, i.e. one measured channel: in a run's CSV its columns are `y`,
/// `y_measured` and `reference` (one output) or `y_i`, `y_measured_i`, `reference_i`.
struct PlantOutput {
  std::string name;  ///< what the plant calls it ("x", "lambda")
  std::string unit;  ///< its SI unit ("" when the plant does not declare it)
  std::string doc;   ///< one line ("position of the mass")
};

class Plant : public ContinuousBlock {
 public:
  using ContinuousBlock::ContinuousBlock;
  /// The outputs, one per channel (size num_outputs()): `vsclab describe` lists them and the
  /// messages about measured channels name them. Default: y_0, y_1, ... with no unit.
  virtual std::vector<PlantOutput> outputs() const;
  /// The signals a gain schedule may follow (gain_schedule.h) besides the time and the
  /// reference: exogenous signals of the plant, functions of time alone that it knows before
  /// a run (the pantograph's train speed). Their `PlantOutput` names, units and docs. Default:
  /// none.
  virtual std::vector<PlantOutput> scheduling_signals() const { return {}; }
  /// The value at time t of scheduling signal `i` (an index into scheduling_signals()).
  virtual double scheduling_signal(std::size_t i, double t) const;
  /// The signals the plant's metrics are computed from (default: none).
  virtual std::vector<std::string> metric_signal_names() const { return {}; }
  /// The plant's own metrics, in output order after the generic ones (default: none).
  virtual std::vector<PlantMetric> metrics() const { return {}; }
  /// The metric signals at (t, x) with the plant's output y (size metric_signal_names()).
  void metric_signals(double t, ConstSpan x, ConstSpan y, Span out) const {
    do_metric_signals(t, x, y, out);
  }
  /// Why the plant's linearisation at (t, x, u) does not describe it (the rule the point breaks,
  /// with the values), or none when it does (the default: any point). The analysis of a loop
  /// (analysis/linear_part.h) refuses such an operating point with this reason.
  std::optional<std::string> operating_point_problem(double t, ConstSpan x, ConstSpan u) const {
    return do_operating_point_problem(t, x, u);
  }

 private:
  virtual void do_metric_signals(double, ConstSpan, ConstSpan, Span) const {}
  virtual std::optional<std::string> do_operating_point_problem(double, ConstSpan,
                                                                ConstSpan) const {
    return std::nullopt;
  }
};

/// The outputs of `plant` in one line: "x [m] (position of the mass), v [m/s] (...)".
std::string outputs_text(const Plant& plant);

}  // namespace vsclab
