#pragma once
/// \file case_record.h
/// One finished run as a line of text: what the journal of a study keeps (so an interrupted
/// study resumes where it stopped), what MPI ranks send to rank 0, and where every result of a
/// study is read from before it is written out. Numbers are written in their shortest
/// round-trip form (non-finite ones as "inf", "-inf", "nan"), so parse(format(x)) == x exactly:
/// a study's files are the same bytes whether its runs were computed in this process, resumed
/// from a journal or received from another rank.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vsclab/core/simulator.h"

namespace vsclab {

struct CaseRecord {
  std::size_t index = 0;     ///< index of the run in Study::runs
  std::string run;           ///< its name
  std::string fingerprint;   ///< of the run's whole configuration (fingerprint_of)
  double wall_time_s = 0.0;  ///< how long it took (not written to any result file)
  RunResult result;
  /// Recorded (t, value) of the signals a convergence table compares with a reference run.
  std::map<std::string, std::vector<std::pair<double, double>>> series;
};

/// One line of JSON, ending with '\n'.
std::string format_case_record(const CaseRecord& r);

/// The record of a line, or nothing if the line is not a complete record (e.g. the last line of
/// a journal cut short by a kill).
std::optional<CaseRecord> parse_case_record(const std::string& line);

/// stable_hash(text) (sweep_random.h) as 16 hex digits.
std::string fingerprint_of(const std::string& text);

}  // namespace vsclab
