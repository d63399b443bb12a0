#include "study/report_config.h"

#include <fmt/format.h>

#include <algorithm>

#include "study/toml_reader.h"
#include "vsclab/core/error.h"

namespace vsclab::loader {
namespace {

const char* const kConvergence = "[[report.convergence]]";

/// The runs of a convergence table: `runs`, then the cases of `sweep`.
void read_convergence_runs(const PreparedStudy& ps, const TableReader& g, ConvergenceConfig& cc) {
  cc.runs = g.strs("runs", false);
  cc.sweep = g.str("sweep", false);
  if (cc.sweep.empty()) return;
  const auto& sweeps = ps.study.sweeps;
  const auto sc = std::find_if(sweeps.begin(), sweeps.end(),
                               [&](const SweepConfig& s) { return s.name == cc.sweep; });
  if (sc == sweeps.end())
    throw ConfigError(fmt::format("{}: {}: sweep = \"{}\" is not a sweep of this study",
                                  g.loc(g.node("sweep")), kConvergence, cc.sweep));
  for (std::size_t i : sc->runs) cc.runs.push_back(ps.study.runs[i].name);
}

/// The reference run exists and it and every run record `signal`.
void check_reference(const StudyFile& file, const PreparedStudy& ps, const TableReader& g,
                     const ConvergenceConfig& cc) {
  if (!file.has_run(cc.reference))
    throw ConfigError(fmt::format("{}: {}: reference = \"{}\" is not a run",
                                  g.loc(g.node("reference")), kConvergence, cc.reference));
  std::vector<std::string> with_ref = cc.runs;
  with_ref.push_back(cc.reference);
  for (const auto& name : with_ref)
    for (std::size_t i = 0; i < ps.study.runs.size(); ++i) {
      if (ps.study.runs[i].name != name) continue;
      const auto cols = ps.simulators[i].signal_names();
      if (std::find(cols.begin(), cols.end(), cc.signal) == cols.end())
        throw ConfigError(fmt::format("{}: {}: run \"{}\" records no signal \"{}\"",
                                      g.loc(g.node("signal")), kConvergence, name, cc.signal));
    }
}

ConvergenceConfig read_convergence(const StudyFile& file, const PreparedStudy& ps,
                                   const toml::table& t) {
  check_keys(file.root(), t, kConvergence,
             {"runs", "sweep", "metric", "title", "reference", "signal", "figure"});
  const TableReader g(file.root(), t, kConvergence);
  ConvergenceConfig cc;
  read_convergence_runs(ps, g, cc);
  cc.metric = g.str("metric", false, "max_abs_error");
  cc.title = g.str("title", false);
  cc.reference = g.str("reference", false);
  cc.signal = g.str("signal", false, "y");
  cc.figure = g.str("figure", false);
  if (!cc.figure.empty() && !safe_file_name(cc.figure))
    throw ConfigError(fmt::format("{}: {}: figure = \"{}\" must be a plain name",
                                  g.loc(g.node("figure")), kConvergence, cc.figure));
  if (!cc.reference.empty()) check_reference(file, ps, g, cc);
  if (cc.runs.size() < 2)
    throw ConfigError(fmt::format("{}: {}: runs needs at least two runs", g.loc(&t), kConvergence));
  for (const auto& name : cc.runs)
    if (!file.has_run(name))
      throw ConfigError(fmt::format("{}: {}: \"{}\" is not a run; runs: {}", g.loc(g.node("runs")),
                                    kConvergence, name, join(file.file_runs())));
  std::vector<std::size_t> runs;
  for (const auto& name : cc.runs)
    for (std::size_t i = 0; i < ps.study.runs.size(); ++i)
      if (ps.study.runs[i].name == name) runs.push_back(i);
  require_metric(MetricSet(ps, runs), cc.metric, g.loc(g.node("metric")), kConvergence, "metric",
                 "the table's runs");
  return cc;
}

}  // namespace

ReportConfig read_report(const StudyFile& file, const PreparedStudy& ps) {
  ReportConfig report;
  report.metrics = {"max_abs_error", "rms_error",  "mean_output",
                    "std_output",    "min_output", "max_output"};
  const toml::table* r = file.root().subtable("report", "study file");
  if (!r) return report;
  check_keys(file.root(), *r, "[report]", {"title", "file", "metrics", "convergence"});
  const TableReader g(file.root(), *r, "[report]");
  report.title = g.str("title", false);
  report.file = g.str("file", false, "report.md");
  if (report.file.empty() || report.file.find_first_of("/\\") != std::string::npos ||
      report.file == "summary.json")
    throw ConfigError(
        fmt::format("{}: [report]: file = \"{}\" must be a plain file name other than summary.json",
                    g.loc(g.node("file")), report.file));
  if (g.node("metrics")) report.metrics = g.strs("metrics", true);
  const MetricSet known(ps);
  for (const auto& m : report.metrics)
    require_metric(known, m, g.loc(g.node("metrics")), "[report]", "metrics", "this study's runs");
  if (const toml::node* c = g.node("convergence")) {
    if (!c->is_array_of_tables())
      throw ConfigError(fmt::format(
          "{}: [report]: convergence must be an array of tables ([[report.convergence]])",
          g.loc(c)));
    for (const auto& e : *c->as_array())
      report.convergence.push_back(read_convergence(file, ps, *e.as_table()));
  }
  return report;
}

}  // namespace vsclab::loader
