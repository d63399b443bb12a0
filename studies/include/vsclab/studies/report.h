#pragma once
/// \file report.h
/// report.md of a study: the metrics of every run beside what the paper reports, convergence
/// tables (observed order of a metric as the step shrinks), exceedance intervals, figures.

#include <string>
#include <vector>

#include "vsclab/studies/runner.h"

namespace vsclab {

std::string make_report(const PreparedStudy& study, const StudyOutcome& outcome,
                        const std::vector<std::string>& figure_files);

}  // namespace vsclab
