#pragma once
/// \file report_sweeps.h
/// The section of report.md on one sweep (private to vsclab_studies): its heading (bases, grid
/// points, draws), the values of its grid keys, the distributions of its random keys, its
/// statistics per base, the case its `select` metric chose and the table of its cases.

#include <string>

#include "vsclab/studies/outcome.h"

namespace vsclab {

/// The markdown section of `sweep`, ending with a blank line.
std::string sweep_section(const PreparedStudy& study, const StudyOutcome& outcome,
                          const SweepConfig& sweep);

}  // namespace vsclab
