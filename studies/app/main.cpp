// vsclab: the command-line front end. Exit codes: 0 success, 1 a run failed (or an I/O error),
// 2 bad input (study file, --set, names, command line).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <chrono>
#include <iostream>
#include <memory>
#include <set>
#include <thread>

#include "vsclab/core/error.h"
#include "vsclab/core/plugin.h"
#include "vsclab/core/saturation.h"
#include "vsclab/core/sensor.h"
#include "vsclab/core/simulator.h"
#include "vsclab/core/version.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/progress.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"
#include "vsclab/studies/transport.h"
#ifdef VSCLAB_WITH_MPI
#include "mpi_transport.h"
#endif

namespace {

using namespace vsclab;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

/// SIGINT/SIGTERM ask the running study to stop cleanly; a second signal kills as usual.
void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

template <class R>
void list_registry(const R& reg) {
  fmt::print("{}:\n", reg.kind());
  for (const auto& [name, e] : reg.entries())
    fmt::print("  {:<20} {}{}\n", name, e.description, e.origin == "built-in" ? "" : "  [plug-in " + e.origin + "]");
}

void print_params(const std::string& title, const std::string& description, const std::vector<ParamSpec>& specs) {
  fmt::print("{}\n  {}\n\n", title, description);
  if (specs.empty()) {
    fmt::print("  (no parameters)\n");
    return;
  }
  fmt::print("  {:<22} {:<13} {:<12} {:<14} {}\n", "parameter", "type", "unit", "default", "rule");
  for (const auto& s : specs) {
    fmt::print("  {:<22} {:<13} {:<12} {:<14} {}\n", s.name, s.type_name(), s.unit.empty() ? "1" : s.unit,
               to_string(s.default_value), s.rule());
    fmt::print("  {:<22} {}\n", "", s.doc);
  }
}

int describe(const Catalog& c, const std::string& name) {
  bool found = false;
  auto try_reg = [&](const auto& reg, const char* kind) {
    if (!reg.contains(name)) return;
    const auto& e = reg.at(name);
    print_params(fmt::format("{} ({}, {})", name, kind, e.origin), e.description, e.params);
    found = true;
  };
  try_reg(c.plants, "plant");
  try_reg(c.actuators, "actuator");
  try_reg(c.filters, "filter");
  try_reg(c.controllers, "controller");
  if (name == "sensor")
    print_params("sensor ([run.sensor] table)", "measurement noise, sample-and-hold and quantization", SensorParams::schema().specs()), found = true;
  if (name == "saturation")
    print_params("saturation ([run.saturation] table)", "bounds of the input applied to the plant", SaturationParams::schema().specs()), found = true;
  if (name == "run")
    print_params("run (keys of a [[run]] or [defaults] table)", "time grid, stepper, reference, metrics and recording",
                 RunSettings::schema().specs()), found = true;
  if (!found) {
    std::vector<std::string> all{"run", "sensor", "saturation"};
    for (const auto& n : c.plants.names()) all.push_back(n);
    for (const auto& n : c.actuators.names()) all.push_back(n);
    for (const auto& n : c.filters.names()) all.push_back(n);
    for (const auto& n : c.controllers.names()) all.push_back(n);
    const std::string near = nearest_name(name, all);
    std::string list;
    for (const auto& n : all) list += (list.empty() ? "" : ", ") + n;
    throw ConfigError(fmt::format("describe: unknown component \"{}\"{}; known: {}", name,
                                  near.empty() ? "" : fmt::format(" (did you mean \"{}\"?)", near), list));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vsclab: design and compare sliding-mode and other controllers on simulated plants"};
  app.set_version_flag("--version", std::string("vsclab ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough();  // --plugin may follow the subcommand
  std::vector<std::string> plugin_files;
  app.add_option("--plugin", plugin_files,
                 "load a plug-in (a shared library with a VSCLAB_PLUGIN entry point) before anything else; repeatable")
      ->allow_extra_args(false);

  auto* run = app.add_subcommand(
      "run",
      "run a study file: simulate every run (on all cores), write CSV signals, sweep tables, summary.json, report.md and "
      "figures. `vsclab sweep` is the same command. An interrupted study, run again into the same folder, resumes: the "
      "runs its journal records are not simulated again. Under mpirun the runs are shared among the processes.");
  run->alias("sweep");
  std::string study_file, out_dir;
  std::vector<std::string> sets;
  bool no_plots = false, quiet = false, fresh = false;
  int threads = -1;
  run->add_option("study", study_file, "study file (TOML)")->required();
  run->add_option("--out,-o", out_dir, "output folder (default: results/<study name>)");
  run->add_option("--set,-s", sets,
                  "override a study key, validated like the file: defaults.<key>=V, all.<key>=V or <run>.<key>=V "
                  "(e.g. test1.controller.V=2500); repeatable")
      ->allow_extra_args(false);
  run->add_flag("--no-plots", no_plots, "write figure scripts but do not call gnuplot");
  run->add_flag("--quiet,-q", quiet, "no per-run lines on stdout and no progress line on stderr");
  run->add_option("--threads,-j", threads,
                  "worker threads (default: one per hardware thread; under mpirun: the hardware threads shared among the "
                  "node's processes)")
      ->check(CLI::Range(1, 1024));
  run->add_flag("--fresh", fresh, "do not resume: simulate every run even if an interrupted run left a journal in the folder");

  auto* list = app.add_subcommand("list", "list the registered components");
  std::string kind;
  list->add_option("kind", kind, "plants | actuators | filters | controllers (default: all)")
      ->check(CLI::IsMember({"plants", "actuators", "filters", "controllers"}));

  auto* desc = app.add_subcommand("describe", "print a component's parameters: unit, default, allowed range, doc");
  std::string name;
  desc->add_option("name", name, "component name (see `vsclab list`), or run | sensor | saturation")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    Catalog catalog = make_builtin_catalog();
    std::set<std::filesystem::path> loaded;  // the same file named twice is loaded once
    auto load_once = [&](const std::filesystem::path& p) {
      std::error_code ec;
      const auto key = std::filesystem::weakly_canonical(p, ec);
      if (loaded.insert(ec ? p : key).second) load_plugin(p, catalog);
    };
    for (const auto& p : plugin_files) load_once(p);
    if (*run)
      for (const auto& p : study_plugins(study_file)) {
        try {
          load_once(p);
        } catch (const ConfigError& e) {
          throw ConfigError(fmt::format("{}: [study] plugins: {}", study_file, e.what()));
        }
      }
    if (*list) {
      if (kind.empty() || kind == "plants") list_registry(catalog.plants);
      if (kind.empty() || kind == "actuators") list_registry(catalog.actuators);
      if (kind.empty() || kind == "filters") list_registry(catalog.filters);
      if (kind.empty() || kind == "controllers") list_registry(catalog.controllers);
      return 0;
    }
    if (*desc) return describe(catalog, name);
    if (*run) {
      const PreparedStudy ps = load_study(study_file, catalog, sets);
      const std::filesystem::path out = out_dir.empty() ? std::filesystem::path("results") / ps.study.name : std::filesystem::path(out_dir);
      std::unique_ptr<CaseTransport> transport;
      int processes_per_node = 1;
#ifdef VSCLAB_WITH_MPI
      if (launched_by_mpi()) {
        transport = std::make_unique<MpiTransport>(&argc, &argv);
        processes_per_node = MpiTransport::local_size();
      }
#endif
      const bool rank0 = !transport || transport->rank() == 0;
      RunOptions opt;
      opt.plots = !no_plots;
      opt.quiet = quiet || !rank0;
      opt.progress = !quiet && stderr_is_terminal() && rank0;
      opt.threads = threads > 0 ? threads
                                : std::max(1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) / processes_per_node);
      opt.fresh = fresh;
      opt.cancel = &g_stop;
      opt.transport = transport.get();
      if (!opt.quiet)
        fmt::print("study {}: {} run(s) -> {}  ({} thread{}{})\n", ps.study.name, ps.study.runs.size(), out.string(), opt.threads,
                   opt.threads > 1 ? "s" : "", transport ? fmt::format(" x {} MPI processes", transport->size()) : "");
      install_signal_handlers();
      StudyOutcome o;
      try {
        o = run_study(ps, out, opt);
      } catch (const std::exception& e) {
#ifdef VSCLAB_WITH_MPI
        if (transport && transport->size() > 1) {
          fmt::print(stderr, "vsclab: error: {}\n", e.what());
          static_cast<MpiTransport*>(transport.get())->abort(1);
        }
#endif
        throw;
      }
      if (o.interrupted) {
        if (rank0)
          fmt::print(stderr,
                     "vsclab: interrupted: {} of {} run(s) complete in {} ({} resumed, {} simulated now; each has its record in "
                     "{}/journal, and its .csv and .json if it writes signals); no summary.json or report was written: run the "
                     "same command again to complete the study (--fresh to start over)\n",
                     o.runs.size(), ps.study.runs.size(), out.string(), o.resumed, o.computed, out.string());
        return 130;
      }
      if (!rank0) return 0;
      if (!quiet) {
        if (o.resumed) fmt::print("resumed {} run(s) from {}; simulated {}\n", o.resumed, (out / "journal").string(), o.computed);
        fmt::print("simulation wall time {:.3f} s (sum over the runs simulated by {}), elapsed {:.3f} s; summary: {}\n",
                   o.simulation_wall_time_s, transport ? "rank 0" : "this process", o.wall_time_s, (out / "summary.json").string());
      }
      if (!o.all_ok()) {
        for (const auto& r : o.runs)
          if (!r.result.ok && !r.failure_allowed) fmt::print(stderr, "vsclab: run {} failed: {}\n", r.name, r.result.reason);
        return 1;
      }
      return 0;
    }

  } catch (const ConfigError& e) {
    fmt::print(stderr, "vsclab: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vsclab: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
