#pragma once
/// \file analysis_outputs.h
/// The files of `vsclab analyze` in its output folder:
///  - analysis.json: per run, the linear part's summary, every prediction (harmonic balance with
///    stability and filtering check, LPRS, exact sampled orbits) and the simulated chattering
///    (NaN written as null);
///  - predictions.csv: one row per prediction, beside the simulated values;
///  - analysis.md: the table of predicted against simulated chattering, and the runs not
///    analysed with the reason;
///  - <run>_W.csv: W(jω) of each analysed run (Bode and Nyquist data), when bode_points > 1.

#include <filesystem>
#include <string>
#include <vector>

#include "analyze/run_analysis.h"

namespace vsclab {

/// Writes the files above for the study `study_name` into `out` (created if needed).
void write_analysis_outputs(const std::filesystem::path& out, const std::string& study_name,
                            const std::vector<RunAnalysis>& runs);

/// The markdown table (analysis.md without its title), for the report.
std::string analysis_table(const std::vector<RunAnalysis>& runs);

}  // namespace vsclab
