#pragma once
/// \file table_source.h
/// A piecewise-linear signal through points (t_i, v_i), t_0 < t_1 < … < t_{n−1}, n ≥ 2:
///
///   r(t) = v_0                                  for t < t_0       (the first value held),
///   r(t) = v_i + s_i (t − t_i),  s_i = (v_{i+1} − v_i) / (t_{i+1} − t_i)
///                                               for t_i ≤ t < t_{i+1},
///   r(t) = v_{n−1}                              for t ≥ t_{n−1}   (the last value held),
///   ṙ = s_i on the piece, 0 on the holds;  r̈ not given.
///
/// derivative_order() is 1: ṙ is the slope of the piece (the right-hand one at a knot); r̈ is 0
/// on each piece but an impulse at each knot, so it is not given in closed form.
///
/// The points are given inline (times_s = [...], values = [...]) or read from a CSV file
/// (file = "..."), exactly one of the two. The file has two comma-separated columns t, value
/// (seconds, signal unit), one point a line; a first line that does not start with a number is
/// a header, blank lines are skipped. A path from a study file is relative to the study file's
/// folder (the loader resolves it); the file is read once, when the source is built.

#include <string>
#include <vector>

#include "vsclab/core/params.h"
#include "vsclab/core/source.h"

namespace vsclab {

/// There is no default table: a TableSourceParams{} gives neither points nor a file and is
/// refused (exactly one of the two is required).
struct TableSourceParams {
  std::vector<double> times_s{};  ///< t_i, strictly increasing [s] (inline points)
  std::vector<double> values{};   ///< v_i, one per time [signal unit] (inline points)
  std::string file{};             ///< CSV file of the points, instead of times_s and values
  static const ParamSchema<TableSourceParams>& schema();
};

class TableSource final : public Source {
 public:
  using Params = TableSourceParams;
  static constexpr const char* kName = "table";
  /// Throws ParamError for a violated rule (see the schema) and, naming `file`, the path and
  /// the line, for a file that is missing, unreadable or not two numeric columns of at least
  /// two points with strictly increasing times.
  explicit TableSource(const Params& p);
  const Params& params() const { return p_; }
  /// The points in use (inline, or as read from the file).
  const std::vector<double>& times_s() const { return times_s_; }
  const std::vector<double>& values() const { return values_; }

 private:
  SourceValue do_evaluate(double t) const override;
  /// W tables side by side: each lane's own evaluate() (Source::lane_by_lane).
  std::unique_ptr<const LaneSource> do_make_lanes(std::span<const Source* const> lanes,
                                                  LaneArch) const override {
    return lane_by_lane<TableSource>(lanes);
  }
  Params p_;
  std::vector<double> times_s_, values_;
};

}  // namespace vsclab
