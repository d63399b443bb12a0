#pragma once
/// \file run_plan.h
/// The plan of a study's runs (private to vsclab_studies), made before anything runs: for each
/// run, the fingerprint of everything that determines its results, and the signals it keeps in
/// memory for the convergence tables of the report and the low-passed curves of time figures.

#include <set>
#include <string>
#include <vector>

#include "vsclab/studies/study.h"

namespace vsclab {

struct RunPlan {
  /// Per run: the fingerprint of its configuration, the vsclab version, its name, description,
  /// whether it writes signals and what it captures. A journal record with another fingerprint
  /// is not resumed.
  std::vector<std::string> fingerprints;
  /// Per run: the signals a convergence table compares with a reference run or a time figure
  /// low-passes (often none).
  std::vector<std::set<std::string>> captured;
};

/// The plan of every run of `study`, in study order.
RunPlan plan_runs(const PreparedStudy& study);

}  // namespace vsclab
