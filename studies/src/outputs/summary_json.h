#pragma once
/// \file summary_json.h
/// The JSON of a study's results (private to vsclab_studies): the entry of each run (what
/// <run>.json holds and summary.json lists under "runs"), the configuration of a run (what its
/// fingerprint covers), the entry of each sweep, and summary.json itself. Keys keep the order
/// they are written in (ordered_json), so the files are the same bytes on every run.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vsclab/studies/study.h"

namespace vsclab {

using Json = nlohmann::ordered_json;

/// The configuration of a run: its settings, the reach band its simulator uses and every
/// component with its effective parameters.
Json config_json(const RunConfig& run, const Simulator& sim);

/// The entry of a run in summary.json (and its <run>.json): status, metrics, exceedances, error
/// profile, configuration and files.
Json run_entry(const RunConfig& run, const Simulator& sim, const RunResult& result);

/// The entry of a sweep in summary.json; `best` is its best case ("" for none), `tables` the
/// files of its tables.
Json sweep_entry(const Study& study, const SweepConfig& sweep, const std::string& best,
                 const std::vector<std::string>& tables);

/// summary.json: the study, the units and directions of the metrics of its runs (generic, then
/// the plants'), the entries of its runs and sweeps, its figures and report.
Json study_summary(const PreparedStudy& study, Json runs, Json sweeps,
                   const std::vector<std::string>& figure_files);

}  // namespace vsclab
