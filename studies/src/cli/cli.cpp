#include "vsclab/studies/cli.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <set>
#include <string>

#include "analyze/analyze_command.h"
#include "cli/catalog_listing.h"
#include "cli/run_command.h"
#include "falsify/falsify_command.h"
#include "tune/tune_command.h"
#include "vsclab/core/error.h"
#include "vsclab/core/plugin.h"
#include "vsclab/core/version.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace vsclab {
namespace {

/// Everything the command line sets.
struct CliArgs {
  std::vector<std::string> plugin_files;
  RunArgs run;
  RunArgs tune;
  RunArgs falsify;
  AnalyzeArgs analyze;
  std::string kind;  ///< list
  std::string name;  ///< describe
};

/// The options `run`, `tune` and `falsify` share, up to -j (each adds its own after them).
void add_study_options(CLI::App& cmd, RunArgs& a, const std::string& study, const std::string& out,
                       const std::string& set, const std::string& quiet,
                       const std::string& threads) {
  cmd.add_option("study", a.study_file, study)->required();
  cmd.add_option("--out,-o", a.out_dir, out);
  cmd.add_option("--set,-s", a.sets, set)->allow_extra_args(false);
  cmd.add_flag("--no-plots", a.no_plots, "write figure scripts but do not call gnuplot");
  cmd.add_flag("--quiet,-q", a.quiet, quiet);
  cmd.add_option("--threads,-j", a.threads, threads)->check(CLI::Range(1, 1024));
}

CLI::App* add_run_command(CLI::App& app, RunArgs& a) {
  auto* run = app.add_subcommand(
      "run",
      "run a study file: simulate every run (on all cores), write CSV signals, sweep tables, "
      "summary.json, report.md and figures. `vsclab sweep` is the same command. An interrupted "
      "study, run again into the same folder, resumes: the runs its journal records are not "
      "simulated again. Under mpirun the runs are shared among the processes.");
  run->alias("sweep");
  add_study_options(*run, a, "study file (TOML)", "output folder (default: results/<study name>)",
                    "override a study key, validated like the file: defaults.<key>=V, "
                    "all.<key>=V or <run>.<key>=V (e.g. test1.controller.V=2500); repeatable",
                    "no per-run lines on stdout and no progress line on stderr",
                    "worker threads (default: one per hardware thread; under mpirun: the "
                    "hardware threads shared among the node's processes)");
  run->add_flag("--no-ensemble", a.no_ensemble,
                "step every sweep case on its own (default: cases without signals that share a "
                "chain are stepped W at a time in SIMD lanes, with the same results)");
  run->add_flag("--fresh", a.fresh,
                "do not resume: simulate every run even if an interrupted run left a journal in "
                "the folder");
  return run;
}

/// `tune` and `falsify`: the same options (search_command.h).
CLI::App* add_search_command(CLI::App& app, RunArgs& a, const std::string& name,
                             const std::string& description, const std::string& sections,
                             const std::string& suffix, const std::string& fresh) {
  auto* cmd = app.add_subcommand(name, description);
  add_study_options(*cmd, a, "study file (TOML) with " + sections + " sections",
                    "output folder (default: results/<study name>_" + suffix + ")",
                    "override a study key, as for `run`",
                    "no lines on stdout and no progress line on stderr",
                    "worker threads (default: one per hardware thread)");
  cmd->add_flag("--fresh", a.fresh, fresh);
  return cmd;
}

CLI::App* add_tune_command(CLI::App& app, RunArgs& a) {
  return add_search_command(
      app, a, "tune",
      "tune a study's design variables ([[tune]] sections, docs/tuning.md): every design's "
      "scenarios run as cases on all cores; writes <out>/<tune>/evaluations.csv, tuned.toml, "
      "figures and <out>/tuning.md. Interrupted, run again into the same folder: it resumes.",
      "[[tune]]", "tuning", "do not resume: remove the tunes' folders first");
}

CLI::App* add_falsify_command(CLI::App& app, RunArgs& a) {
  return add_search_command(
      app, a, "falsify",
      "search a sweep's uncertainty box for the scenario that breaks a design ([[falsify]] "
      "sections, docs/falsification.md), with a random-draw baseline on the same budget; "
      "writes <out>/<falsify>/evaluations.csv, worst.toml, worst/ and <out>/falsify.md. "
      "Interrupted, run again into the same folder: it resumes.",
      "[[falsify]]", "falsify", "do not resume: remove the sections' folders first");
}

CLI::App* add_analyze_command(CLI::App& app, AnalyzeArgs& a) {
  auto* an = app.add_subcommand(
      "analyze",
      "predict the chattering of a study's runs (describing functions, harmonic balance, LPRS, "
      "exact sampled orbits; docs/chattering.md) and put it beside their simulated chattering: "
      "analysis.json, predictions.csv, analysis.md. The study's [analysis] table chooses runs "
      "and options.");
  an->add_option("study", a.study_file, "study file (TOML)")->required();
  an->add_option("--out,-o", a.out_dir, "output folder (default: results/<study name>/analysis)");
  an->add_option("--set,-s", a.sets, "override a study key, as for `run`")->allow_extra_args(false);
  an->add_flag("--quiet,-q", a.quiet, "no lines on stdout");
  an->add_flag("--no-plots", a.no_plots, "write figure scripts and data but do not call gnuplot");
  an->add_option("--threads,-j", a.threads, "worker threads (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  return an;
}

/// The whole command line: global options and the subcommands `run`, `tune`, `analyze`,
/// `falsify`, `list`, `describe`.
struct Commands {
  CLI::App* run;
  CLI::App* list;
  CLI::App* describe;
  CLI::App* tune;
  CLI::App* analyze;
  CLI::App* falsify;
};

Commands add_commands(CLI::App& app, CliArgs& a) {
  app.set_version_flag("--version", std::string("vsclab ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough();  // --plugin may follow the subcommand
  app.add_option("--plugin", a.plugin_files,
                 "load a plug-in (a shared library with a VSCLAB_PLUGIN entry point) before "
                 "anything else; repeatable")
      ->allow_extra_args(false);
  Commands c{add_run_command(app, a.run),
             nullptr,
             nullptr,
             add_tune_command(app, a.tune),
             add_analyze_command(app, a.analyze),
             add_falsify_command(app, a.falsify)};
  c.list = app.add_subcommand("list", "list the registered components");
  c.list
      ->add_option("kind", a.kind,
                   "plants | actuators | filters | controllers | sources | surfaces (default: all)")
      ->check(
          CLI::IsMember({"plants", "actuators", "filters", "controllers", "sources", "surfaces"}));
  c.describe = app.add_subcommand(
      "describe", "print a component's parameters: unit, default, allowed range, doc");
  c.describe
      ->add_option("name", a.name,
                   "component name (see `vsclab list`), or run | sensor | saturation")
      ->required();
  return c;
}

/// Loads each plug-in file once: a file named twice (by --plugin and by a study's `plugins`
/// key, or twice by either) is the same canonical path, loaded the first time only. A copy at
/// another path is another library, and its components clash with the first one's.
class PluginLoader {
 public:
  explicit PluginLoader(Catalog& catalog) : catalog_(catalog) {}
  void load(const std::filesystem::path& p) {
    std::error_code ec;
    const auto key = std::filesystem::weakly_canonical(p, ec);
    if (loaded_.insert(ec ? p : key).second) load_plugin(p, catalog_);
  }

 private:
  Catalog& catalog_;
  std::set<std::filesystem::path> loaded_;
};

/// The built-in catalog, the program's own components, then the plug-ins of --plugin and of the
/// `plugins` key of `study` (the study file of `run`, `tune`, `analyze` or `falsify`; "" for
/// none).
Catalog make_catalog(const CliOptions& options, const CliArgs& a, const std::string& study) {
  Catalog catalog = make_builtin_catalog();
  catalog.set_origin(kLinkedOrigin);
  for (const auto& add : options.components) add(catalog);
  catalog.set_origin("built-in");
  PluginLoader plugins(catalog);
  for (const auto& p : a.plugin_files) plugins.load(p);
  if (!study.empty())
    for (const StudyPlugin& p : study_plugin_entries(study)) {
      try {
        plugins.load(p.path);
      } catch (const ConfigError& e) {
        throw ConfigError(
            fmt::format("{}: [study] plugins: \"{}\": {}", p.where, p.written, e.what()));
      }
    }
  return catalog;
}

/// When the first word of the command line that is neither an option nor --plugin's file is no
/// command of `app`, the message that says so and lists the commands ("" otherwise): CLI11
/// reports it only as "A subcommand is required".
std::string unknown_command(const CLI::App& app, int argc, char** argv) {
  const auto commands = app.get_subcommands([](const CLI::App*) { return true; });
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--plugin") {
      ++i;
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    std::string names;
    for (const CLI::App* c : commands) {
      if (c->check_name(word)) return "";
      names += (names.empty() ? "" : ", ") + c->get_name();
      for (const std::string& alias : c->get_aliases()) names += " (or " + alias + ")";
    }
    return fmt::format("\"{}\" is not a command; commands: {} (vsclab --help)", word, names);
  }
  return "";
}

}  // namespace

int cli_main(int argc, char** argv, const CliOptions& options) {
  CLI::App app{"vsclab: design and compare sliding-mode and other controllers on simulated plants"};
  CliArgs a;
  const Commands cmd = add_commands(app, a);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (const std::string message = unknown_command(app, argc, argv); !message.empty()) {
      fmt::print(stderr, "vsclab: error: {}\n", message);
      return 2;
    }
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const std::string study = cmd.run->parsed()       ? a.run.study_file
                              : cmd.tune->parsed()    ? a.tune.study_file
                              : cmd.analyze->parsed() ? a.analyze.study_file
                              : cmd.falsify->parsed() ? a.falsify.study_file
                                                      : std::string();
    const Catalog catalog = make_catalog(options, a, study);
    if (cmd.list->parsed()) list_components(catalog, a.kind);
    if (cmd.describe->parsed()) describe_component(catalog, a.name);
    if (cmd.run->parsed()) return run_command(a.run, catalog, options.transport, &argc, &argv);
    if (cmd.tune->parsed()) return tune_command(a.tune, catalog, options.transport, &argc, &argv);
    if (cmd.analyze->parsed()) return analyze_command(a.analyze, catalog);
    if (cmd.falsify->parsed())
      return falsify_command(a.falsify, catalog, options.transport, &argc, &argv);
    return 0;
  } catch (const ConfigError& e) {
    fmt::print(stderr, "vsclab: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vsclab: error: {}\n", e.what());
    return 1;
  }
}

int cli_main(int argc, char** argv, std::vector<RegisterFunction> components) {
  CliOptions options;
  options.components = std::move(components);
  return cli_main(argc, argv, options);
}

}  // namespace vsclab
