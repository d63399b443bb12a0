#include "tune/tune_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "vsclab/studies/progress.h"
#include "vsclab/studies/tuning.h"

namespace vsclab {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_tune_signal(int) { g_stop.store(true); }

}  // namespace

CLI::App* add_tune_command(CLI::App& app, RunArgs& a) {
  auto* tune = app.add_subcommand(
      "tune",
      "tune a study's design variables ([[tune]] sections, docs/tuning.md): every design's "
      "scenarios run as cases on all cores; writes <out>/<tune>/evaluations.csv, tuned.toml, "
      "figures and <out>/tuning.md. Interrupted, run again into the same folder: it resumes.");
  tune->add_option("study", a.study_file, "study file (TOML) with [[tune]] sections")->required();
  tune->add_option("--out,-o", a.out_dir, "output folder (default: results/<study name>_tuning)");
  tune->add_option("--set,-s", a.sets, "override a study key, as for `run`")
      ->allow_extra_args(false);
  tune->add_flag("--no-plots", a.no_plots, "write figure scripts but do not call gnuplot");
  tune->add_flag("--quiet,-q", a.quiet, "no lines on stdout and no progress line on stderr");
  tune->add_option("--threads,-j", a.threads, "worker threads (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  tune->add_flag("--fresh", a.fresh, "do not resume: remove the tunes' folders first");
  return tune;
}

int tune_command(const RunArgs& a, const Catalog& catalog) {
  // Every process of an MPI job would run the whole tuning into the same folder: refuse it.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
      throw std::runtime_error(
          "`vsclab tune` runs in one process (its threads share each batch): run it without "
          "mpirun");
  RunOptions opt;
  opt.plots = !a.no_plots;
  opt.quiet = true;
  opt.progress = !a.quiet && stderr_is_terminal();
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.threads = a.threads > 0 ? a.threads : hw;
  opt.fresh = a.fresh;
  g_stop.store(false);
  opt.cancel = &g_stop;
  std::signal(SIGINT, on_tune_signal);
  std::signal(SIGTERM, on_tune_signal);
  const std::filesystem::path study(a.study_file);
  const std::filesystem::path out =
      a.out_dir.empty() ? std::filesystem::path("results") / (study.stem().string() + "_tuning")
                        : std::filesystem::path(a.out_dir);
  const TuningOutcome o = tune_study(study, catalog, a.sets, out, opt);
  if (o.interrupted) {
    fmt::print(stderr,
               "vsclab: interrupted: run the same command again to resume the tuning "
               "from the journals in {}\n",
               out.string());
    return 130;
  }
  bool all = true;
  for (const auto& t : o.tunes) {
    all = all && t.feasible;
    if (!a.quiet)
      fmt::print(
          "tune {}: {} evaluations, best objective {:.6g}{} (validation {:.6g}) at {} = "
          "{}; {}\n",
          t.name, t.evaluations, t.objective, t.feasible ? "" : " INFEASIBLE",
          t.validation_objective, fmt::join(t.keys, ", "), fmt::join(t.best, ", "),
          t.tuned_file.string());
  }
  if (!a.quiet)
    fmt::print("elapsed {:.1f} s; report: {}\n", o.wall_time_s, (out / "tuning.md").string());
  return all ? 0 : 1;
}

}  // namespace vsclab
