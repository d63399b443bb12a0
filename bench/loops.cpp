#include "loops.h"

#include <map>
#include <stdexcept>

#include "vsclab/studies/builtin.h"

namespace vsclab::bench {

std::filesystem::path study_file(const std::string& name) {
  return std::filesystem::path(VSCLAB_SOURCE_DIR) / "studies" / name;
}

const std::vector<PreparedStudy>& benchmark_studies() {
  static const std::vector<PreparedStudy> studies = [] {
    std::vector<PreparedStudy> out;
    for (const char* name : {"paper.toml", "compare.toml"})
      out.push_back(load_study(study_file(name), builtin_catalog()));
    return out;
  }();
  return studies;
}

const PreparedStudy& paper_study() { return benchmark_studies().front(); }

namespace {
std::size_t paper_index(const std::string& name) {
  const auto& runs = paper_study().study.runs;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (runs[i].name == name) return i;
  throw std::out_of_range("studies/paper.toml has no run \"" + name + "\"");
}
}  // namespace

const Simulator& paper_simulator(const std::string& name) {
  return paper_study().simulators[paper_index(name)];
}
const RunConfig& paper_run(const std::string& name) {
  return paper_study().study.runs[paper_index(name)];
}

std::string combination_key(const RunConfig& run) {
  std::string filters;
  for (const auto& f : run.filters) filters += (filters.empty() ? "" : "+") + f.type;
  if (filters.empty()) filters = "none";
  return run.plant.type + "/" + run.actuator.type + "/" + filters + "/" + run.controller.type;
}

const std::vector<LoopCombination>& distinct_loops() {
  static const std::vector<LoopCombination> loops = [] {
    std::vector<LoopCombination> out;
    std::map<std::string, std::size_t> index;
    for (const PreparedStudy& ps : benchmark_studies())
      for (const RunConfig& rc : ps.study.runs) {
        const std::string key = combination_key(rc);
        auto [it, fresh] = index.emplace(key, out.size());
        if (fresh) out.push_back({key, ps.study.name, &rc, 0});
        ++out[it->second].runs;
      }
    return out;
  }();
  return loops;
}

Simulator make_simulator(const RunConfig& run, const std::function<void(RunSettings&)>& edit) {
  RunSettings s = run.settings;
  if (edit) edit(s);
  return Simulator(build_loop(run, builtin_catalog()), s);
}

void set_steps(RunSettings& s, std::int64_t steps) {
  s.t_end_s = s.t0_s + static_cast<double>(steps) * s.step_s;
  if (s.t_eval_start_s >= s.t_end_s) s.t_eval_start_s = s.t0_s;
}

}  // namespace vsclab::bench
