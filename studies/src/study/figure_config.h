#pragma once
/// \file figure_config.h
/// The `[[figure]]` tables read into FigureConfig: time plots of recorded signals (kind "time"),
/// Bode plots of blocks of a run ("bode"), and a sweep's metric against a key ("sweep_map"), per
/// base run ("sweep_box") or over two grid keys ("sweep_grid"). Runs, signals, blocks, sweeps,
/// metrics and specifications are checked against the prepared runs.

#include <vector>

#include "study/study_file.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// Throws ConfigError at the offending key.
std::vector<FigureConfig> read_figures(const StudyFile& file, const PreparedStudy& ps);

}  // namespace vsclab::loader
