#include "analyze/report_predictions.h"

#include <fmt/format.h>

#include <algorithm>

#include "analyze/analysis_config.h"
#include "analyze/prediction_rows.h"
#include "analyze/run_analysis.h"
#include "outputs/report_text.h"
#include "study/study_file.h"

namespace vsclab {
namespace {

/// The rows of one run: every harmonic-balance and LPRS orbit, the sampled orbits as one row
/// (often tens coexist), and the number dropped.
std::string run_rows(const std::string& name, const std::string& law,
                     const analysis::Predictions& p) {
  std::string md;
  int sampled = 0, n_min = 0, n_max = 0;
  for (const PredictionRow& w : prediction_rows(p)) {
    if (w.method == "sampled_orbit") {
      n_min = sampled ? std::min(n_min, w.half_period) : w.half_period;
      n_max = std::max(n_max, w.half_period);
      ++sampled;
      continue;
    }
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", name, law,
                      w.method == "lprs"              ? "LPRS"
                      : w.method == "lprs_asymmetric" ? "LPRS, asymmetric"
                                                      : "harmonic balance",
                      report_number(w.frequency_hz), report_number(w.sigma_amplitude),
                      escape_pipes(w.stability), escape_pipes(w.check));
  }
  if (sampled)
    md += fmt::format("| {} | {} | {} sampled orbit(s), N = {} … {} | | | | |\n", name, law,
                      sampled, n_min, n_max);
  if (!p.dropped.empty())
    md += fmt::format("| {} | {} | {} orbit(s) dropped (not predictions) | | | | |\n", name, law,
                      p.dropped.size());
  return md;
}

}  // namespace

std::string report_predictions(const PreparedStudy& ps, const std::string& study_file) {
  const std::string file = study_file.empty() ? ps.study.source.string() : study_file;
  {
    const loader::StudyFile sf(file, nullptr, {});
    if (!sf.root().subtable("analysis", "study file")) return "";
  }
  const AnalysisConfig c = read_analysis_config(file, ps);
  std::string md =
      "\n## Predicted chattering\n\nThe study has an `[analysis]` table: the orbits predicted "
      "for its runs (docs/chattering.md; `vsclab analyze` puts them beside σ's simulated "
      "chattering). f and a(σ): the orbit's frequency and σ's amplitude; stability: Loeb's "
      "criterion, and for the LPRS ρ of the exact orbit's Poincaré map.\n\n"
      "| run | law | prediction | f [Hz] | a(σ) | stability | check |\n"
      "|---|---|---|---:|---:|---|---|\n";
  for (std::size_t i = 0; i < ps.study.runs.size(); ++i) {
    const bool named = std::find(c.runs.begin(), c.runs.end(), i) != c.runs.end();
    if ((c.runs_given && !named) || no_describing_function(ps.simulators[i])) continue;
    const RunAnalysis a = analyse_run(ps.study.runs[i], ps.simulators[i], c, false);
    md += run_rows(a.name, a.controller, *a.predictions);
  }
  return md;
}

}  // namespace vsclab
