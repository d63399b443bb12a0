#pragma once
/// \file tuning_figures.h
/// The figures of a tuning (private to vsclab_studies): gnuplot scripts that read the tuning's
/// CSV files in its folder — the convergence (best fitness so far against evaluations, every
/// evaluation's fitness as points) and, for nsga2, the Pareto front of the first two objective
/// terms with its knee point marked.

#include <filesystem>
#include <string>
#include <vector>

#include "tune/tuning_run.h"

namespace vsclab {

std::string convergence_script(const TuneConfig& tune, const TuneRun& run);
std::string pareto_script(const TuneConfig& tune, const TuneRun& run);

/// Writes <dir>/<name>.gp and, when `plots`, runs gnuplot on it in `dir` (<name>.png added to
/// `made`); a failing gnuplot is a warning: the script stays for the user.
void write_figure(const std::filesystem::path& dir, const std::string& name,
                  const std::string& script, bool plots, std::vector<std::string>& made);

}  // namespace vsclab
