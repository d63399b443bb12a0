// Run-time plug-ins: a valid one is first-class (listed, described, usable in a study, conformance
// over it), and each kind of bad file is refused with a message naming the file and the problem.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/error.h"
#include "vsclab/core/lanes.h"
#include "vsclab/core/plugin.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace {

namespace fs = std::filesystem;

using Result = vsclab_test::CliResult;
using vsclab_test::cli;

std::string expect_refused(const std::string& file) {
  vsclab::Catalog c = vsclab::make_builtin_catalog();
  try {
    vsclab::load_plugin(file, c);
  } catch (const vsclab::ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " was accepted";
  return {};
}

TEST(Plugins, ValidPluginIsFirstClass) {
  vsclab::Catalog c = vsclab::make_builtin_catalog();
  vsclab::load_plugin(GOOD_PLUGIN, c);
  ASSERT_TRUE(c.controllers.contains("test_constant"));
  EXPECT_EQ(c.controllers.at("test_constant").origin, GOOD_PLUGIN);
  EXPECT_EQ(c.controllers.create("test_constant", {{"u0", 3.0}})->num_outputs(), 1);

  const Result list = cli(std::string("--plugin ") + GOOD_PLUGIN + " list controllers");
  EXPECT_EQ(list.code, 0);
  EXPECT_NE(list.out.find("test_constant"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find(std::string("[plug-in ") + GOOD_PLUGIN + "]"), std::string::npos)
      << list.out;
  const Result desc = cli(std::string("describe test_constant --plugin ") + GOOD_PLUGIN);
  EXPECT_EQ(desc.code, 0);
  EXPECT_NE(desc.out.find("u0"), std::string::npos) << desc.out;

  // In a study, through --plugin and through [study] plugins.
  const fs::path dir = fs::temp_directory_path() / ("vsclab_plugin_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string body =
      "[[run]]\nname = \"r\"\nt_end_s = 0.1\nplant = { type = \"mass_spring_damper\" }\n"
      "controller = { type = \"test_constant\", u0 = 2.0 }\n";
  std::ofstream(dir / "a.toml") << "[study]\nname = \"a\"\n" << body;
  std::ofstream(dir / "b.toml") << "[study]\nname = \"b\"\nplugins = [\"" << GOOD_PLUGIN << "\"]\n"
                                << body;
  Result r = cli("run " + (dir / "a.toml").string() + " --out " + (dir / "oa").string() +
                 " --no-plots --quiet");
  EXPECT_EQ(r.code, 2);  // without the plug-in the controller is unknown
  EXPECT_NE(r.out.find("unknown controller \"test_constant\""), std::string::npos) << r.out;
  r = cli("run --plugin " + std::string(GOOD_PLUGIN) + " " + (dir / "a.toml").string() + " --out " +
          (dir / "oa").string() + " --no-plots --quiet");
  EXPECT_EQ(r.code, 0) << r.out;
  r = cli("run " + (dir / "b.toml").string() + " --out " + (dir / "ob").string() +
          " --no-plots --quiet");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(dir / "ob" / "summary.json"));
  fs::remove_all(dir);
}

/// A sweep of `law` (a controller table's inline keys) on the mass-spring-damper over 8 random
/// masses, without signals (so in lanes by default), through `plugin`: its sweep table.
std::string sweep_table(const std::string& plugin, const std::string& law, const fs::path& dir,
                        bool lanes) {
  fs::create_directories(dir);
  std::ofstream(dir / "s.toml")
      << "[study]\nname = \"s\"\nseed = 3\n[[run]]\nname = \"r\"\nt_end_s = 0.5\nstep_s = 1e-4\n"
         "reference = 0.01\nplant = { type = \"mass_spring_damper\" }\nactuator = { type = "
         "\"ideal_gain\" }\ncontroller = { "
      << law
      << " }\n[[sweep]]\nname = \"w\"\nbase = \"r\"\ndraws = 8\nsignals = false\n"
         "[sweep.random]\n\"plant.mass_kg\" = { uniform_rel = 0.3 }\n";
  const fs::path out = dir / (lanes ? "lanes" : "scalar");
  const Result r = cli("--plugin " + plugin + " sweep " + (dir / "s.toml").string() + " --out " +
                       out.string() + " --no-plots --quiet -j 1" + (lanes ? "" : " --no-ensemble"));
  EXPECT_EQ(r.code, 0) << r.out;
  return vsclab_test::slurp(out / "sweep_w.csv");
}

TEST(Plugins, APluginsLawRunsInLanesWithItsScalarBitsAndOneWithoutLanesInTheScalarPath) {
  // The example's twisting law has a lane sample (examples/custom_controller/twisting.h);
  // the good plug-in's constant law has none.
  vsclab::Catalog c = vsclab::make_builtin_catalog();
  vsclab::load_plugin(TWISTING_PLUGIN, c);
  vsclab::load_plugin(GOOD_PLUGIN, c);
  const vsclab::LaneArch arch = vsclab::best_lane_arch();
  if (arch != vsclab::LaneArch::Scalar) {
    for (const char* name : {"twisting", "test_constant"}) {
      std::vector<std::unique_ptr<const vsclab::Controller>> owned;
      std::vector<const vsclab::Controller*> laws;
      for (int l = 0; l < vsclab::lane_width(arch); ++l) {
        owned.push_back(c.controllers.create(name, {}));
        laws.push_back(owned.back().get());
      }
      EXPECT_EQ(laws[0]->make_lanes(laws, arch) != nullptr, std::string(name) == "twisting")
          << name;
    }
  }
  const fs::path dir = vsclab_test::scratch("plugins", "lanes");
  for (const auto& [plugin, law] :
       {std::pair<std::string, std::string>{TWISTING_PLUGIN,
                                            "type = \"twisting\", r1 = 40.0, r2 = 20.0"},
        std::pair<std::string, std::string>{GOOD_PLUGIN, "type = \"test_constant\", u0 = 2.0"}}) {
    SCOPED_TRACE(law);
    const std::string lanes = sweep_table(plugin, law, dir, true);
    EXPECT_NE(lanes.find("w_007"), std::string::npos) << lanes;
    EXPECT_EQ(lanes, sweep_table(plugin, law, dir, false));
    // The same study in this process, with the plug-ins' catalog: the sweep's 8 cases went in
    // lanes (the twisting law sampled on them, the constant law lane by lane), so the tables
    // above compare the lanes with the scalar path. The base run writes signals: scalar.
    vsclab::RunOptions o;
    o.plots = false;
    o.quiet = true;
    o.threads = 1;
    const vsclab::StudyOutcome run =
        vsclab::run_study(vsclab::load_study(dir / "s.toml", c), dir / "in_process", o);
    EXPECT_EQ(run.in_lanes, arch == vsclab::LaneArch::Scalar ? 0u : 8u);
  }
  fs::remove_all(dir);
}

TEST(Plugins, OtherApiVersionIsRefused) {
  const std::string msg = expect_refused(OLD_VERSION_PLUGIN);
  EXPECT_NE(msg.find(OLD_VERSION_PLUGIN), std::string::npos) << msg;
  EXPECT_NE(msg.find("plug-in API version 999, this vsclab has version " +
                     std::to_string(VSCLAB_PLUGIN_API_VERSION)),
            std::string::npos)
      << msg;
  const Result r = cli(std::string("--plugin ") + OLD_VERSION_PLUGIN + " list");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("version 999"), std::string::npos) << r.out;
}

TEST(Plugins, LibraryWithoutEntryPointIsRefused) {
  const std::string msg = expect_refused(NO_ENTRY_LIBRARY);
  EXPECT_NE(msg.find(NO_ENTRY_LIBRARY), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a vsclab plug-in: the entry point vsclab_plugin_api_version is missing"),
            std::string::npos)
      << msg;
}

TEST(Plugins, NameClashIsRefusedAndLeavesTheCatalogUntouched) {
  vsclab::Catalog c = vsclab::make_builtin_catalog();
  try {
    vsclab::load_plugin(CLASH_PLUGIN, c);
    FAIL() << "clash accepted";
  } catch (const vsclab::ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(CLASH_PLUGIN), std::string::npos) << msg;
    EXPECT_NE(
        msg.find(
            "controller \"vsc2\" clashes with an existing component of that name (from built-in)"),
        std::string::npos)
        << msg;
  }
  EXPECT_EQ(c.controllers.at("vsc2").origin, "built-in");
  // Loading the same valid plug-in twice is a clash too.
  vsclab::load_plugin(GOOD_PLUGIN, c);
  try {
    vsclab::load_plugin(GOOD_PLUGIN, c);
    FAIL() << "second load accepted";
  } catch (const vsclab::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(std::string("(from ") + GOOD_PLUGIN + ")"),
              std::string::npos)
        << e.what();
  }
}

TEST(Plugins, CliLoadsAFileNamedTwiceOnceAndRefusesACopy) {
  // The same file by --plugin twice, and by another spelling of its path: loaded once.
  const fs::path good(GOOD_PLUGIN);
  const std::string other_spelling = (good.parent_path() / "." / good.filename()).string();
  Result r = cli("--plugin " + good.string() + " --plugin " + other_spelling + " list controllers");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("test_constant"), std::string::npos) << r.out;
  // By --plugin and by the study's plugins key: loaded once, the study runs.
  const fs::path dir = vsclab_test::scratch("plugins", "twice");
  std::ofstream(dir / "s.toml") << "[study]\nname = \"s\"\nplugins = [\"" << good.string()
                                << "\"]\n[[run]]\nname = \"r\"\nt_end_s = 0.1\n"
                                   "plant = { type = \"mass_spring_damper\" }\n"
                                   "controller = { type = \"test_constant\" }\n";
  r = cli("--plugin " + good.string() + " run " + (dir / "s.toml").string() + " --out " +
          (dir / "out").string() + " --no-plots --quiet");
  EXPECT_EQ(r.code, 0) << r.out;
  // A copy at another path is another library: its controller clashes with the first's.
  const fs::path copy = dir / "copy_of_good_plugin.so";
  fs::copy_file(good, copy);
  r = cli("--plugin " + good.string() + " --plugin " + copy.string() + " list controllers");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("plug-in " + copy.string() +
                       ": controller \"test_constant\" clashes with "
                       "an existing component of that name (from " +
                       good.string() + ")"),
            std::string::npos)
      << r.out;
  fs::remove_all(dir);
}

TEST(Plugins, NotALibraryIsRefused) {
  const fs::path f =
      fs::temp_directory_path() / ("vsclab_not_a_lib_" + std::to_string(::getpid()) + ".so");
  std::ofstream(f) << "this is a text file\n";
  const std::string msg = expect_refused(f.string());
  EXPECT_NE(msg.find(f.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("not a shared library"), std::string::npos) << msg;
  const Result r = cli("--plugin " + f.string() + " list");
  EXPECT_EQ(r.code, 2);
  fs::remove(f);
  const std::string missing = expect_refused("/nonexistent/libnothing.so");
  EXPECT_NE(missing.find("/nonexistent/libnothing.so: no such file"), std::string::npos) << missing;
}

}  // namespace
