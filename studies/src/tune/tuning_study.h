#pragma once
/// \file tuning_study.h
/// A study loaded for tuning (private to vsclab_studies): the prepared study, its [[tune]]
/// sections, and the open study file, which resolves a design's cases with the same layers as
/// `vsclab run` (the design just above each case's own layer, study_file.h).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "study/study_file.h"
#include "tune/tune_config.h"
#include "vsclab/core/catalog.h"

namespace vsclab {

struct TuningStudy {
  std::unique_ptr<loader::StudyFile> file;
  PreparedStudy prepared;
  std::vector<TuneConfig> tunes;
};

/// Loads and validates `path` (with `vsclab run --set` overrides) and its [[tune]] sections.
TuningStudy load_tuning_study(const std::filesystem::path& path, const Catalog& catalog,
                              const std::vector<std::string>& overrides);

}  // namespace vsclab
