// The study loader: the orchestration of its named steps. Each step is a unit of its own:
//   study_file     the TOML document, [study], the [[run]] index, [defaults], extends, --set
//   sweep_config   a [[sweep]] table (its metrics checked once its cases are built);
//   sweep_cases    its cases as typed override layers
//   run_resolver   a run's layers -> RunConfig through the schemas
//   loop_builder   RunConfig -> ClosedLoop and Simulator, component errors at their keys
//   figure_config  [[figure]];  report_config  [report] and [[report.convergence]]
#include "vsclab/studies/study.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <map>

#include "certify/specification_config.h"
#include "falsify/falsify_config.h"
#include "study/figure_config.h"
#include "study/report_config.h"
#include "study/run_resolver.h"
#include "study/study_file.h"
#include "study/study_loader.h"
#include "sweeps/sweep_cases.h"
#include "sweeps/sweep_config.h"
#include "tune/tune_config.h"

namespace vsclab {
namespace {

/// Resolves and builds every run — the file's, then the sweeps' cases — and links each sweep
/// to its cases.
void prepare_runs(const loader::StudyFile& file, const Catalog& catalog, PreparedStudy& ps) {
  Study& st = ps.study;
  std::vector<std::string> names = file.file_runs();
  names.insert(names.end(), file.generated_runs().begin(), file.generated_runs().end());
  for (const auto& name : names) {
    RunConfig& rc = st.runs.emplace_back(loader::resolve_run(file.run_source(name), catalog));
    for (const auto& sc : st.sweeps)
      if (sc.name == rc.sweep) rc.write_signals = sc.signals;
    ps.simulators.push_back(build_simulator(rc, catalog));
  }
  std::map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < st.runs.size(); ++i) index_of[st.runs[i].name] = i;
  for (auto& sc : st.sweeps)
    for (std::size_t c = 0; c < sc.values.size(); ++c)
      sc.runs.push_back(index_of.at(fmt::format("{}_{:03}", sc.name, c)));
}

}  // namespace

PreparedStudy load_study_file(loader::StudyFile& file, const Catalog& catalog) {
  PreparedStudy ps;
  Study& st = ps.study;
  st.source = file.source();
  file.check_top_level();
  file.read_study_table(st);
  file.index_runs();
  st.sweeps = loader::read_sweeps(file, st.seed, [&](const std::string& name) {
    return loader::resolve_run(file.run_source(name), catalog);
  });
  file.check_override_targets();
  prepare_runs(file, catalog, ps);
  loader::check_sweep_metrics(file, ps);
  st.specifications = loader::read_specifications(file, ps);  // a sweep_grid figure names one
  st.figures = loader::read_figures(file, ps);
  st.report = loader::read_report(file, ps);
  loader::read_tunes(file, ps);      // `run` refuses a bad [[tune]] too; `tune` reads them again
  loader::read_falsifies(file, ps);  // and a bad [[falsify]]
  return ps;
}

std::vector<StudyPlugin> study_plugin_entries(const std::filesystem::path& file) {
  std::vector<StudyPlugin> out;
  try {
    const toml::table doc = toml::parse_file(file.string());
    if (const toml::array* a = doc["study"]["plugins"].as_array())
      for (const auto& e : *a)
        if (const auto* s = e.as_string()) {
          std::filesystem::path p(s->get());
          const toml::source_position at = e.source().begin;
          out.push_back({p.is_absolute() ? p : file.parent_path() / p, s->get(),
                         fmt::format("{}:{}:{}", file.string(), at.line, at.column)});
        }
  } catch (const toml::parse_error&) {
  }
  return out;
}

std::vector<std::filesystem::path> study_plugins(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> out;
  for (const StudyPlugin& p : study_plugin_entries(file)) out.push_back(p.path);
  return out;
}

PreparedStudy load_study(const std::filesystem::path& file, const Catalog& catalog,
                         const std::vector<std::string>& overrides) {
  loader::StudyFile study_file(file.string(), nullptr, overrides);
  return load_study_file(study_file, catalog);
}

PreparedStudy load_study_text(const std::string& text, const std::string& source_name,
                              const Catalog& catalog, const std::vector<std::string>& overrides) {
  loader::StudyFile study_file(source_name, &text, overrides);
  return load_study_file(study_file, catalog);
}

}  // namespace vsclab
