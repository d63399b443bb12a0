#include "vsclab/studies/outcome.h"

#include <cmath>
#include <limits>

namespace vsclab {

bool StudyOutcome::all_ok() const {
  for (const auto& r : runs)
    if (!r.result.ok && !r.failure_allowed) return false;
  return true;
}

std::string best_case(const PreparedStudy& ps, const StudyOutcome& outcome, const SweepConfig& sc) {
  if (sc.select.empty()) return {};
  std::string best;
  double best_v = std::numeric_limits<double>::infinity();
  for (std::size_t i : sc.runs) {
    const RunResult& r = outcome.runs[i].result;
    const double v = r.metrics.value(sc.select);
    if (r.ok && std::isfinite(v) && v < best_v) {  // strict: ties go to the first case
      best_v = v;
      best = ps.study.runs[i].name;
    }
  }
  return best;
}

}  // namespace vsclab
