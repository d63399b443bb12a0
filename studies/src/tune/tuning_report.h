#pragma once
/// \file tuning_report.h
/// tuning.md, the report of a study's tunings (private to vsclab_studies): a summary table of
/// the tunes, then per tune its set-up, the variables (bounds, start, tuned), training and
/// validation statistics of the start and of the tuned design side by side (the generalization
/// gap), the convergence figure and, for nsga2, the Pareto front.

#include <string>
#include <vector>

#include "tune/tuning_run.h"
#include "tune/tuning_study.h"

namespace vsclab {

std::string tuning_report(const TuningStudy& study, const std::vector<TuneRun>& runs,
                          const std::vector<std::vector<std::string>>& figures);

}  // namespace vsclab
