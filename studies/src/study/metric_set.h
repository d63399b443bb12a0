#pragma once
/// \file metric_set.h
/// The metrics a set of runs reports (private to vsclab_studies): the generic ones of every run
/// (metric_infos()), then the metrics declared by the runs' plants (Plant::metrics()), each once,
/// in the order they are first seen. What a study file may name in `[report] metrics`, a sweep's
/// `select` and `stats`, a sweep figure's `y` or a convergence table's `metric`, and the columns,
/// units and directions of the tables and files that show those runs.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vsclab/core/metrics.h"
#include "vsclab/studies/study_config.h"

namespace vsclab {

class MetricSet {
 public:
  /// The metrics of the runs `runs` (indices into the study's runs).
  MetricSet(const PreparedStudy& study, const std::vector<std::size_t>& runs);
  /// The metrics of every run of the study.
  explicit MetricSet(const PreparedStudy& study);

  /// Generic metrics first (metric_infos() order), then plant metrics in first-seen order.
  const std::vector<MetricDescription>& metrics() const { return metrics_; }
  /// The metric called `name`, or nullptr.
  const MetricDescription* find(std::string_view name) const;
  /// Per plant type of the runs that declares metrics, the names it declares (for messages).
  const std::vector<std::pair<std::string, std::vector<std::string>>>& plant_metrics() const {
    return plant_metrics_;
  }

 private:
  void add_run(const PreparedStudy& study, std::size_t run);

  std::vector<MetricDescription> metrics_;
  std::vector<std::pair<std::string, std::vector<std::string>>> plant_metrics_;
};

/// The value of `name` in a run's metrics if the run reports it (every generic metric, and the
/// metrics its plant declared); nothing otherwise. A reported value may be NaN (e.g. no
/// chattering, a reaching time never reached).
std::optional<double> reported_value(const Metrics& metrics, std::string_view name);

}  // namespace vsclab
