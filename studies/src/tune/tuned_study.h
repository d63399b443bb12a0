#pragma once
/// \file tuned_study.h
/// The tuned study file (private to vsclab_studies): the study's document with the design set in
/// the base runs of the training sweep — a study that `vsclab run` accepts unchanged, whose
/// training cases then are exactly the cases the tuning evaluated for that design.

#include <string>
#include <vector>

#include "tune/tune_config.h"
#include "tune/tuning_study.h"

namespace vsclab {

/// The text of tuned.toml for `design` (the variables' values) of `tune`.
std::string tuned_study_text(const TuningStudy& study, const TuneConfig& tune,
                             const std::vector<double>& design);

}  // namespace vsclab
