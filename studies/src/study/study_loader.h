#pragma once
/// \file study_loader.h
/// The study loader's steps on an open study file (private to vsclab_studies): what load_study
/// does once the file is read. A tuning keeps the StudyFile to resolve its designs' cases.

#include "study/study_file.h"
#include "vsclab/core/catalog.h"
#include "vsclab/studies/study_config.h"

namespace vsclab {

/// Validates `file` and builds every run (the file's and the sweeps' cases); the cases are
/// added to `file` as generated runs.
PreparedStudy load_study_file(loader::StudyFile& file, const Catalog& catalog);

}  // namespace vsclab
