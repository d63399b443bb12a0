#include "analyze/analyze_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "analyze/analysis_config.h"
#include "analyze/analysis_figures.h"
#include "analyze/analysis_outputs.h"
#include "analyze/run_analysis.h"
#include "vsclab/core/error.h"
#include "vsclab/studies/output_files.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

namespace fs = std::filesystem;

/// The runs to analyse (indices) and the runs skipped with their reason, in study order.
std::vector<std::size_t> selected_runs(const PreparedStudy& ps, const AnalysisConfig& c,
                                       std::vector<RunAnalysis>& skipped) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i) {
    const bool named = std::find(c.runs.begin(), c.runs.end(), i) != c.runs.end();
    if (c.runs_given && !named) continue;
    // A named run without a describing function is refused by read_analysis_config.
    const auto why = no_describing_function(ps.simulators[i]);
    if (why) {
      RunAnalysis r;
      r.name = ps.study.runs[i].name;
      r.controller = ps.simulators[i].loop().controller->type_name();
      r.skipped = *why;
      skipped.push_back(std::move(r));
    } else {
      out.push_back(i);
    }
  }
  if (out.empty())
    throw ConfigError(
        fmt::format("{}: no run of study \"{}\" has a controller with a describing "
                    "function (smc1, vsc2, super_twisting, ...): nothing to analyse",
                    ps.study.source.string(), ps.study.name));
  return out;
}

/// analyse_run over `runs` on `threads` threads; the first error is rethrown.
std::vector<RunAnalysis> analyse_all(const PreparedStudy& ps, const AnalysisConfig& c,
                                     const std::vector<std::size_t>& runs, int threads) {
  std::vector<RunAnalysis> out(runs.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex m;
  auto work = [&] {
    for (std::size_t k; (k = next++) < runs.size();) {
      try {
        out[k] = analyse_run(ps.study.runs[runs[k]], ps.simulators[runs[k]], c);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
        next = runs.size();
      }
    }
  };
  std::vector<std::thread> pool;
  const auto n = static_cast<std::size_t>(std::max(1, threads));
  for (std::size_t i = 0; i < std::min(n, runs.size()); ++i) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

/// Every analysed run and every skipped one, in study order.
std::vector<RunAnalysis> in_study_order(const PreparedStudy& ps, std::vector<RunAnalysis> a,
                                        std::vector<RunAnalysis> skipped) {
  a.insert(a.end(), std::make_move_iterator(skipped.begin()),
           std::make_move_iterator(skipped.end()));
  std::vector<RunAnalysis> out;
  for (const auto& rc : ps.study.runs)
    for (auto& r : a)
      if (r.name == rc.name) out.push_back(std::move(r));
  return out;
}

}  // namespace

StudyAnalysis analyse_study(const AnalyzeArgs& args, const Catalog& catalog,
                            const SelectedRuns& on_selected) {
  std::vector<std::string> study_sets, analysis_sets;
  for (const std::string& set : args.sets)
    (is_analysis_set(set) ? analysis_sets : study_sets).push_back(set);
  StudyAnalysis a{load_study(args.study_file, catalog, study_sets), {}, {}, 0};
  a.config = read_analysis_config(args.study_file, a.study, analysis_sets);
  std::vector<RunAnalysis> skipped;
  const std::vector<std::size_t> runs = selected_runs(a.study, a.config, skipped);
  a.skipped = skipped.size();
  if (on_selected) on_selected(a.study, runs.size(), a.skipped);
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = args.threads > 0 ? args.threads : hw;
  a.runs =
      in_study_order(a.study, analyse_all(a.study, a.config, runs, threads), std::move(skipped));
  return a;
}

std::vector<std::string> write_study_analysis(const StudyAnalysis& a,
                                              const std::filesystem::path& out, bool plots) {
  write_analysis_outputs(out, a.study.study.name, a.runs);
  return write_analysis_figures(out, a.study, a.runs, a.config, plots);
}

int analyze_command(const AnalyzeArgs& args, const Catalog& catalog) {
  auto out_of = [&](const std::string& study) {
    return args.out_dir.empty() ? fs::path("results") / study / "analysis" : fs::path(args.out_dir);
  };
  const StudyAnalysis a = analyse_study(
      args, catalog, [&](const PreparedStudy& ps, std::size_t analysed, std::size_t skipped) {
        if (!args.quiet)
          fmt::print("analyze {}: {} run(s) with a describing function ({} without) -> {}\n",
                     ps.study.name, analysed, skipped, out_of(ps.study.name).string());
        check_output_folder(out_of(ps.study.name));  // before the analysis, not after it
      });
  const fs::path out = out_of(a.study.study.name);
  const std::vector<std::string> pngs = write_study_analysis(a, out, !args.no_plots);
  int failed = 0;
  for (const auto& r : a.runs)
    if (r.predictions && !r.simulated.ok) {
      ++failed;
      fmt::print(stderr, "vsclab: run {} failed: {}\n", r.name, r.simulated.reason);
    }
  if (!args.quiet) {
    fmt::print("{}\n", (out / "analysis.md").string());
    for (const auto& png : pngs) fmt::print("{}\n", (out / png).string());
  }
  return failed ? 1 : 0;
}

}  // namespace vsclab
