// Reliability of the study command: identical results for identical inputs, a clean stop on
// SIGINT (complete files or none), and bad study files refused before anything runs.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "../test_constants.h"
#include "cli_support.h"

namespace {

namespace fs = std::filesystem;

using vsclab_test::run_cli;
using vsclab_test::slurp;

fs::path rel_scratch(const std::string& what) { return vsclab_test::scratch("rel", what); }

TEST(Reliability, SameStudyAndSeedGiveByteIdenticalFiles) {
  const fs::path d = rel_scratch("determinism");
  const std::string study = std::string(VSCLAB_SOURCE_DIR) + "/studies/paper.toml";
  ASSERT_EQ(run_cli("run " + study + " --out " + (d / "a").string() + " --no-plots --quiet"), 0);
  ASSERT_EQ(run_cli("run " + study + " --out " + (d / "b").string() + " --no-plots --quiet"), 0);
  std::size_t compared = 0;
  for (const auto& e : fs::directory_iterator(d / "a")) {
    if (!e.is_regular_file()) continue;
    const fs::path other = d / "b" / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_TRUE(slurp(e.path()) == slurp(other))
        << e.path().filename() << " differs between two identical runs";
    ++compared;
  }
  EXPECT_GE(compared, 2u * 7u + 2u);  // a .csv and a .json per run, summary.json, report.md
  fs::remove_all(d);
}

TEST(Reliability, SigintLeavesCompleteFilesOrNone) {
  const fs::path d = rel_scratch("sigint");
  const fs::path out = d / "out", err = d / "stderr.txt";
  const std::string study = std::string(VSCLAB_SOURCE_DIR) + "/studies/paper.toml";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen(err.c_str(), "w", stderr);
    std::freopen("/dev/null", "w", stdout);
    execl(VSCLAB_CLI, VSCLAB_CLI, "run", study.c_str(), "--out", out.c_str(), "--no-plots", "--set",
          "all.t_end_s=200", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Interrupt during the second run: the first is complete, the second is not.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(out / "test1.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(fs::exists(out / "test1.json")) << "the first run did not finish in time";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "report.md"));
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".part") << e.path();
    if (e.path().extension() == ".csv") {  // every CSV left is complete: its run's JSON exists
      fs::path json = e.path();
      json.replace_extension(".json");
      EXPECT_TRUE(fs::exists(json)) << e.path() << " has no summary: it is a partial result";
    }
  }
  EXPECT_TRUE(fs::exists(out / "test1.csv"));
  EXPECT_FALSE(fs::exists(out / "test2.csv") && !fs::exists(out / "test2.json"));
  const std::string msg = slurp(err);
  EXPECT_NE(msg.find("interrupted"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no summary.json or report was written"), std::string::npos) << msg;
  fs::remove_all(d);
}

struct BadStudy {
  const char* name;
  const char* text;
  const char* expect;    ///< a piece of the message
  bool add_run = false;  ///< append a valid [[run]] named "r" (so the error is the only one)
};

constexpr const char* kRun =
    "[[run]]\nname = \"r\"\nt_end_s = 0.1\nplant = { type = \"mass_spring_damper\" }\ncontroller = "
    "{ type = \"pi\" }\n";

class BadStudies : public ::testing::TestWithParam<BadStudy> {};

TEST_P(BadStudies, RefusedWithExit2AndNoOutput) {
  const BadStudy& b = GetParam();
  const fs::path d = rel_scratch(std::string("bad_") + b.name);
  std::ofstream(d / "s.toml") << b.text << (b.add_run ? kRun : "");
  std::string out;
  EXPECT_EQ(run_cli("run " + (d / "s.toml").string() + " --out " + (d / "out").string() +
                        " --no-plots --quiet",
                    &out),
            2);
  EXPECT_NE(out.find(b.expect), std::string::npos) << out;
  EXPECT_NE(out.find("s.toml"), std::string::npos) << out;  // names the file
  EXPECT_FALSE(fs::exists(d / "out"));
  fs::remove_all(d);
}

const BadStudy kBad[] = {
    {"no_study_table", "[[run]]\nname = \"r\"\n", "missing the [study] table"},
    {"no_study_name", "[study]\ndescription = \"x\"\n", "missing required key \"name\""},
    {"no_runs", "[study]\nname = \"s\"\n", "at least one [[run]]"},
    {"run_as_one_table", "[study]\nname = \"s\"\n[run]\nname = \"r\"\n",
     "s.toml:3:1: run must be an array of tables ([[run]], one per run)"},
    {"list_with_a_string",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\", x0 = "
     "[\"a\", 1] }\ncontroller = { type = \"vsc2\" }\n",
     "s.toml:5:39: run \"r\", plant (double_integrator): x0 = [ 'a', 1 ] must be a list of "
     "numbers"},
    {"figure_name_with_a_space",
     "[study]\nname = \"s\"\n[[figure]]\nname = \"my fig\"\nruns = [\"r\"]\nsignals = [\"y\"]\n",
     "s.toml:4:8: [[figure]]: name = \"my fig\" must be non-empty without '/', '\\', '.' or "
     "spaces (it names the figure's files)",
     true},
    {"sweep_name_with_a_space",
     "[study]\nname = \"s\"\n[[sweep]]\nname = \"a b\"\nbase = \"r\"\ndraws = 2\n[sweep.random]\n"
     "\"plant.mass_kg\" = { uniform_rel = 0.1 }\n",
     "s.toml:4:8: [[sweep]]: name = \"a b\" must be non-empty without '/', '\\', '.' or spaces "
     "(it names the sweep's files)",
     true},
    {"string_for_a_component",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = \"mass_spring_damper\"\n"
     "controller = { type = \"vsc2\" }\n",
     "s.toml:5:9: run \"r\": plant = \"mass_spring_damper\" must be a table, { key = value, ... }"},
    {"table_for_a_number",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "sensor = { seed = { a = 1 } }\ncontroller = { type = \"vsc2\" }\n",
     "s.toml:6:12: run \"r\", sensor: seed = {...} must be a number, a string, true or false, or a "
     "list of numbers"},
    {"unknown_section", "[study]\nname = \"s\"\n[[runs]]\nname = \"r\"\n", "did you mean \"run\""},
    {"no_plant_type",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\ncontroller = { type = \"pi\" }\n",
     "missing [plant] table"},
    {"no_controller",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"pantograph\" }\n",
     "missing [controller]"},
    {"unknown_plant",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"pantografh\" }\ncontroller "
     "= { type = \"pi\" }\n",
     "did you mean \"pantograph\""},
    {"duplicate_run", "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\n[[run]]\nname = \"r\"\n",
     "already defined"},
    {"extends_cycle",
     "[study]\nname = \"s\"\n[[run]]\nname = \"a\"\nextends = \"b\"\n[[run]]\nname = "
     "\"b\"\nextends = \"a\"\n",
     "cycle"},
    {"extends_not_a_name",
     "[study]\nname = \"s\"\n[[run]]\nname = \"a\"\nextends = 5\nplant = { type = "
     "\"mass_spring_damper\" }\ncontroller = { type = \"pi\" }\n",
     "s.toml:5:11: run \"a\": extends = 5 must be the name of another run"},
    {"grid_value_not_a_list",
     "[study]\nname = \"s\"\n[[sweep]]\nname = \"g\"\nbase = \"r\"\n[sweep.grid]\n"
     "\"controller.kp\" = 5\n",
     "s.toml:7:19: sweep \"g\": grid.\"controller.kp\" = 5 must be a non-empty list of values",
     true},
    {"study_plugin_missing", "[study]\nname = \"s\"\nplugins = [\"libnothing.so\"]\n",
     "s.toml:3:12: [study] plugins: \"libnothing.so\": plug-in ", true},
    {"eval_window_after_end", "[study]\nname = \"s\"\n[defaults]\nt_eval_start_s = 1.0\n",
     "t_eval_start_s = 1", true},
    {"period_not_multiple",
     "[study]\nname = \"s\"\n[defaults]\nstep_s = 1e-3\nsensor = { sample_period_s = 1.5e-3 }\n",
     "sample_period_s = 0.0015 must be a positive integer multiple", true},
    {"wrong_type", "[study]\nname = \"s\"\n[defaults]\nstep_s = \"fast\"\n",
     "step_s = \"fast\" has the wrong type", true},
    {"nan_value", "[study]\nname = \"s\"\n[defaults]\nreference = nan\n",
     "reference = nan must be a finite number", true},
    {"negative_step", "[study]\nname = \"s\"\n[defaults]\nstep_s = -1e-4\n",
     "step_s = -0.0001 must be > 0", true},
    {"bad_figure_signal",
     "[study]\nname = \"s\"\n[[figure]]\nname = \"f\"\nruns = [\"r\"]\nsignals = [\"y_00\"]\n",
     "did you mean \"y_0\"", true},
    {"bad_sweep_key",
     "[study]\nname = \"s\"\n[[sweep]]\nname = \"w\"\nbase = \"r\"\ngrid = { \"controller.kpp\" = "
     "[1.0] }\n",
     "did you mean \"kp\"", true},
    {"study_name_path", "[study]\nname = \"../x\"\n", "must be a plain folder name"},
    {"malformed", "[study\nname = \"s\"\n", "malformed TOML"},
    // The general loop (issue #13): sources, surfaces, per-channel sensors.
    {"negative_frequency",
     "[study]\nname = \"s\"\n[defaults]\nreference = { type = \"sine\", amplitude = 1.0, "
     "frequency_hz = -2.0 }\n",
     "s.toml:4:47: run \"r\", reference (sine): frequency_hz = -2 must be > 0 (Hz)", true},
    {"unsorted_table",
     "[study]\nname = \"s\"\n[defaults]\ndisturbance = { input = { type = \"table\", times_s = "
     "[0.0, 0.2, 0.1], values = [0.0, 1.0, 2.0] } }\n",
     "s.toml:4:43: run \"r\", disturbance.input (table): times_s = [0, 0.2, 0.1] must satisfy "
     "times_s strictly increasing",
     true},
    {"missing_csv",
     "[study]\nname = \"s\"\n[defaults]\nreference = { type = \"table\", file = "
     "\"/nonexistent/profile.csv\" }\n",
     "s.toml:4:31: run \"r\", reference (table): file = \"/nonexistent/profile.csv\" must be a CSV "
     "file: no such file",
     true},
    {"unknown_source", "[study]\nname = \"s\"\n[defaults]\nreference = { type = \"sinus\" }\n",
     "s.toml:4:22: run \"r\", reference: unknown source \"sinus\" (did you mean \"sine\"?); known "
     "sources: ",
     true},
    {"unknown_surface",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"mass_spring_damper\" }\n"
     "controller = { type = \"smc1\", surface = { type = \"lineer\" } }\n",
     "s.toml:6:50: run \"r\", controller.surface: unknown surface \"lineer\" (did you mean "
     "\"linear\"?); known surfaces: error, linear; plug-ins add components"},
    {"surface_length",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"smc1\", surface = { type = \"linear\", c = [1.5, 1.0, 0.5] } }\n",
     "s.toml:6:60: run \"r\", controller.surface (linear): c = [1.5, 1, 0.5] must have one "
     "coefficient per measured channel: the plant has 2 output(s), c has 3"},
    {"surface_length_names_the_outputs",  // the mass-spring-damper measures x and v
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"mass_spring_damper\" }\n"
     "controller = { type = \"smc1\", surface = { type = \"linear\", c = [1.0] } }\n",
     "s.toml:6:60: run \"r\", controller.surface (linear): c = [1] must have one coefficient per "
     "measured channel: the plant has 2 output(s), c has 1; the plant (mass_spring_damper) "
     "measures x [m] (position of the mass), v [m/s] (velocity of the mass x')"},
    {"surface_on_measurement_law",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"pi\", surface = { type = \"linear\", c = [1.5, 1.0] } }\n",
     "s.toml:6:39: run \"r\", controller.surface (linear): closed loop: the controller (pi) acts "
     "on the measurement, not on a sliding variable"},
    {"sensor_list_length",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"smc1\" }\nsensor = { std_dev = [1e-3, 1e-3, 1e-3] }\n",
     "s.toml:7:12: run \"r\", sensor (sensor): std_dev = [0.001, 0.001, 0.001] must have 1 value "
     "(every channel) or 2 (one per plant output); it has 3"},
    // Gain schedules (gain_schedule.h, schedule_config.h).
    {"schedule_on_an_unknown_signal",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"vsc2\", V = { schedule = \"speed\", knots = [0.0, 1.0], values = "
     "[1.0, 2.0] } }\n",
     "s.toml:6:31: run \"r\", controller (vsc2): schedule = \"speed\" is not a signal of this "
     "loop; "
     "signals: time [s], reference (channel 0)"},
    {"schedule_knots_not_increasing",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"vsc2\", V = { schedule = \"time\", knots = [0.0, 1.0, 1.0], values "
     "= [1.0, 2.0, 3.0] } }\n",
     "s.toml:6:31: run \"r\", controller (vsc2): the schedule of V: knots must be strictly "
     "increasing: knot 3 = 1 follows knot 2 = 1"},
    {"schedule_value_out_of_range",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"vsc2\", beta = { schedule = \"time\", knots = [0.0, 1.0], values = "
     "[0.6, 1.2] } }\n",
     "s.toml:6:94: run \"r\", controller (vsc2): beta.values[2] = 1.2 must be in (0.5, 1)"},
    {"schedule_of_a_block_on_a_varying_signal",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"vsc2\" }\nfilters = [{ type = \"first_order_lag\", tau_s = { "
     "schedule = \"time\", knots = [0.0, 1.0], values = [0.1, 0.2] } }]\n",
     "s.toml:7:40: run \"r\", filters[1] (first_order_lag): tau_s follows a schedule on time, "
     "which varies during the run (0 at t = 0 s, 0.0001 at t = 0.0001 s); a block's parameter "
     "may follow a schedule only on a signal constant over the run"},
    {"schedule_of_a_law_that_has_none",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\" }\n"
     "controller = { type = \"passive\", u0 = { schedule = \"time\", knots = [0.0, 1.0], values = "
     "[1.0, 2.0] } }\n",
     "s.toml:6:34: run \"r\", controller (passive): u0 cannot follow a schedule: the parameters of "
     "this law that can: none"},
    {"schedule_of_a_plant_parameter",
     "[study]\nname = \"s\"\n[[run]]\nname = \"r\"\nplant = { type = \"double_integrator\", "
     "gain = { schedule = \"time\", knots = [0.0, 1.0], values = [1.0, 2.0] } }\ncontroller = { "
     "type = \"vsc2\" }\n",
     "s.toml:5:39: run \"r\", plant (double_integrator): gain = {...} must be a number: only the "
     "parameters of the controller, the filters and the actuator may follow a schedule"},
};

INSTANTIATE_TEST_SUITE_P(Study, BadStudies, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadStudy>& i) {
                           return std::string(i.param.name);
                         });

TEST(OutputFolder, UnderAFileIsRefusedNamingTheFileForEveryCommand) {
  // --out inside a path whose parent is a file: each command that writes a folder says which
  // folder and which part of its path is a file (exit code 1, an error that is not the study's),
  // and writes nothing.
  const fs::path d = rel_scratch("out_under_a_file");
  std::ofstream(d / "afile") << "not a folder\n";
  const fs::path out = d / "afile" / "out";
  const std::string data = vsclab_test::kData.string() + "/";
  for (const std::string& command :
       {"run " + data + "sweep_small.toml", "tune " + data + "tune_msd.toml",
        "falsify " + data + "falsify_msd.toml", "analyze " + data + "analysis_features.toml"}) {
    SCOPED_TRACE(command);
    std::string msg;
    EXPECT_EQ(run_cli(command + " --out " + out.string() + " --no-plots --quiet", &msg), 1);
    EXPECT_NE(msg.find("cannot create the output folder " + out.string() + ": " +
                       (d / "afile").string() + " is a file, not a folder"),
              std::string::npos)
        << msg;
  }
  // The folder itself a file.
  std::string msg;
  EXPECT_EQ(run_cli("run " + data + "sweep_small.toml --out " + (d / "afile").string() +
                        " --no-plots --quiet",
                    &msg),
            1);
  EXPECT_NE(msg.find((d / "afile").string() + " is a file, not a folder"), std::string::npos)
      << msg;
  EXPECT_EQ(slurp(d / "afile"), "not a folder\n");
  fs::remove_all(d);
}

}  // namespace
