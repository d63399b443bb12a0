#pragma once
/// \file report_predictions.h
/// The predicted chattering in `vsclab run`'s report, for a study with an `[analysis]` table:
/// for each run the analysis would analyse (analysis_config.h), every predicted orbit with its
/// stability and checks (prediction_rows.h), without simulating again. The comparison with the
/// simulated σ is `vsclab analyze`'s (analysis.md), which the section points to.

#include <string>

#include "vsclab/studies/study_config.h"

namespace vsclab {

/// The report section ("" when the study file has no [analysis] table). Throws ConfigError as
/// `vsclab analyze` does for a bad [analysis] table or a loop without a linear part. `file`: the
/// study file to read [analysis] from ("" : the study's source; the Python module passes a copy
/// of a study given as text).
std::string report_predictions(const PreparedStudy& ps, const std::string& file = "");

}  // namespace vsclab
