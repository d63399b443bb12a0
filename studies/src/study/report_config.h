#pragma once
/// \file report_config.h
/// `[report]` and its `[[report.convergence]]` tables read into ReportConfig: the report's
/// title, file and metrics, and the convergence tables (runs or a sweep's cases, a metric, a
/// reference run and the signal compared with it).

#include "study/study_file.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// Throws ConfigError at the offending key.
ReportConfig read_report(const StudyFile& file, const PreparedStudy& ps);

}  // namespace vsclab::loader
