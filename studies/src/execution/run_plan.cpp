#include "execution/run_plan.h"

#include <map>

#include "outputs/summary_json.h"
#include "vsclab/core/version.h"
#include "vsclab/studies/case_record.h"

namespace vsclab {
namespace {

/// Run name → the signals the convergence tables compare (the reference's and each run's) and
/// those the time figures low-pass.
std::map<std::string, std::set<std::string>> signals_to_capture(const Study& st) {
  std::map<std::string, std::set<std::string>> capture;
  for (const auto& c : st.report.convergence) {
    if (c.reference.empty()) continue;
    capture[c.reference].insert(c.signal);
    for (const auto& r : c.runs) capture[r].insert(c.signal);
  }
  for (const auto& f : st.figures)
    if (!f.lowpass.empty())
      for (const auto& r : f.runs) capture[r].insert(f.lowpass.begin(), f.lowpass.end());
  return capture;
}

std::string fingerprint(const RunConfig& rc, const Simulator& sim,
                        const std::set<std::string>& captured) {
  Json key = config_json(rc, sim);
  key["vsclab_version"] = kVersion;
  key["name"] = rc.name;
  key["description"] = rc.description;
  key["write_signals"] = rc.write_signals;
  key["captured"] = captured;
  return fingerprint_of(key.dump());
}

}  // namespace

RunPlan plan_runs(const PreparedStudy& ps) {
  const Study& st = ps.study;
  const auto capture = signals_to_capture(st);
  RunPlan plan;
  plan.captured.resize(st.runs.size());
  plan.fingerprints.reserve(st.runs.size());
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const auto it = capture.find(st.runs[i].name);
    if (it != capture.end()) plan.captured[i] = it->second;
    plan.fingerprints.push_back(fingerprint(st.runs[i], ps.simulators[i], plan.captured[i]));
  }
  return plan;
}

}  // namespace vsclab
