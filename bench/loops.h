#pragma once
/// \file loops.h
/// The closed loops the studies actually use, found at run time: every run of
/// studies/paper.toml and studies/compare.toml (sweep cases included) is reduced to its
/// combination of component types — plant / actuator / filter chain / controller — and each
/// distinct combination is represented by the first run that has it. Parameter values, the
/// sensor and the run settings do not make a new combination.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vsclab/studies/study.h"

namespace vsclab::bench {

/// <source>/studies/<name>.
std::filesystem::path study_file(const std::string& name);

/// The studies the benchmarks draw their loops from, loaded once with the built-in catalog.
const std::vector<PreparedStudy>& benchmark_studies();
/// The paper study (the first of benchmark_studies()).
const PreparedStudy& paper_study();
/// The simulator of the run `name` of the paper study; throws std::out_of_range if absent.
const Simulator& paper_simulator(const std::string& name);
const RunConfig& paper_run(const std::string& name);

/// "pantograph/second_order/integrator+first_order_lag/vsc2" ("none" for no filter).
std::string combination_key(const RunConfig& run);

struct LoopCombination {
  std::string key;                 ///< combination_key()
  std::string study;               ///< the study of the representative run
  const RunConfig* run = nullptr;  ///< the representative run (the first with this key)
  int runs = 0;                    ///< how many runs of the studies share this combination
};

/// The distinct combinations, in the order their first run appears (paper first).
const std::vector<LoopCombination>& distinct_loops();

/// A simulator for `run` with its settings edited by `edit` (e.g. another stepper or length).
Simulator make_simulator(const RunConfig& run, const std::function<void(RunSettings&)>& edit = {});

/// Settings of `s` shortened (or lengthened) to exactly `steps` steps from t0_s; the
/// evaluation window starts at t0_s if it would start after the end.
void set_steps(RunSettings& s, std::int64_t steps);

}  // namespace vsclab::bench
