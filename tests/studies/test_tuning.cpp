// `vsclab tune` (issue #15): a known optimum found, a constrained optimum reached from an
// infeasible start, the same evaluations on 1 and 2 threads, a resumed tuning's table equal to an
// uninterrupted one's, tuned.toml rerun to the reported objective, and bad [[tune]] sections
// refused with exit 2 at file:line:col. Adversarial tuning (issue #22): each round's worst
// scenario in the next round's training set, the stop rule, the same bytes again, and bad
// `adversarial` tables refused.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../test_constants.h"
#include "cli_support.h"
#include "pareto_check.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"
#include "vsclab/studies/tuning.h"

namespace {

using vsclab_test::cli;
using vsclab_test::csv_rows;
using vsclab_test::dominates;
using vsclab_test::front_and_knee;
using vsclab_test::scratch;
using vsclab_test::slurp;
using vsclab_test::Terms;

using vsclab_test::kData;

vsclab::TuningOutcome tune(const std::string& file, const std::filesystem::path& out, int threads,
                           std::vector<std::string> sets = {},
                           const std::atomic<bool>* cancel = nullptr,
                           std::function<void(std::size_t)> on_run = nullptr) {
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = threads;
  opt.cancel = cancel;
  opt.on_run_done = std::move(on_run);
  return vsclab::tune_study(kData / file, vsclab::make_builtin_catalog(), sets, out, opt);
}

const vsclab::TuneResult& named(const vsclab::TuningOutcome& o, const std::string& name) {
  for (const auto& t : o.tunes)
    if (t.name == name) return t;
  throw std::runtime_error("no tune " + name);
}

/// `file` of the test data with each `from` replaced by its `to`, written into `dir`.
std::filesystem::path variant(const std::string& file, const std::filesystem::path& dir,
                              const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string text = slurp(kData / file);
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const auto out = dir / ("variant_" + file);
  std::ofstream(out) << text;
  return out;
}

TEST(Tuning, CmaesFindsTheKnownOptimum) {
  const auto out = scratch("tuning", "optimum");
  const auto o = tune("tune_msd.toml", out, 2);
  const auto& t = named(o, "u0");
  ASSERT_EQ(t.best.size(), 1u);
  // u0* = k r = 1 N; the objective there is the transient's residue, below 2e-5 m.
  EXPECT_NEAR(t.best[0], 1.0, 1e-3);
  EXPECT_LT(t.objective, 2e-5);
  EXPECT_TRUE(t.feasible);
  EXPECT_EQ(t.evaluations, 160u);
}

TEST(Tuning, TunedStudyEditsOnlyTheDesignAndFlagsAnActiveBound) {
  // tune_msd.toml with the bound u0 <= 0.5 N below the optimum 1 N, and a run that extends the
  // tuned base.
  const auto dir = scratch("tuning", "tuned_text");
  const auto file = variant(
      "tune_msd.toml", dir,
      {{"controller = { type = \"passive\", u0 = 2.5 }\n",
        "controller = { type = \"passive\", u0 = 2.5 }\n\n[[run]]\nname = \"copy\"  # its own u0\n"
        "extends = \"open_loop\"\n"},
       {"max = 3.0 }]\nobjective = { metric = \"rms_error\"",
        "max = 0.5 }]\nobjective = { metric = \"rms_error\""},
       {"budget = 160", "budget = 16"},
       {"budget = 160", "budget = 16"}});
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = 2;
  const auto o = vsclab::tune_study(file, vsclab::make_builtin_catalog(), {}, dir / "out", opt);
  const auto& t = named(o, "u0");
  ASSERT_EQ(t.best.size(), 1u);
  EXPECT_EQ(t.best[0], 0.5);  // exactly the bound
  const std::string tuned = slurp(t.tuned_file);
  // The file as written, comments and layout kept, with the design's value edited in, shortest.
  const std::string original = slurp(file);
  EXPECT_NE(tuned.find(original.substr(0, original.find("[study]"))), std::string::npos) << tuned;
  EXPECT_NE(tuned.find("controller = { type = \"passive\", u0 = 0.5 }\n"), std::string::npos)
      << tuned;
  EXPECT_NE(tuned.find("name = \"copy\"  # its own u0\n"), std::string::npos) << tuned;
  // The run that extends the base keeps its own u0; only the base changes.
  const auto ps = vsclab::load_study(t.tuned_file, vsclab::make_builtin_catalog());
  for (const auto& rc : ps.study.runs) {
    if (!rc.sweep.empty()) continue;
    EXPECT_EQ(std::get<double>(rc.controller.effective.at("u0")), rc.name == "copy" ? 2.5 : 0.5)
        << rc.name;
  }
  // The report flags the bound, and gives the chattering beside the objective.
  const std::string md = slurp(dir / "out/tuning.md");
  EXPECT_NE(md.find("| `controller.u0` | [0, 0.5] | linear | 0.5 | 0.5 | **max** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**Active bounds**: `controller.u0` = 0.5 (its max 0.5)."), std::string::npos)
      << md;
  EXPECT_EQ(md.find("**Active bounds**", md.find("## Tune `constrained`")), std::string::npos)
      << md;  // the constrained optimum, 0.8 N, is inside its bounds
  EXPECT_NE(md.find("| scenarios chattering (chatter_frequency_hz found) | 0 | — | 0 | — |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| median command_tv_per_s [u]/s | 0 | — | 0 | — |"), std::string::npos)
      << md;  // a constant command does not vary
  EXPECT_NE(md.find("Chattering: no chatter frequency in the tuned design's 3 finished training "
                    "scenarios"),
            std::string::npos)
      << md;
}

TEST(Tuning, TheReportSaysWhenTheTunedDesignChatters) {
  // A relay on the mass-spring-damper's position: a sampled limit cycle (about 25 Hz) whatever
  // its gain, which the objective, the band, does not see.
  const auto dir = scratch("tuning", "chatter");
  const auto file = dir / "relay.toml";
  std::ofstream(file) << "[study]\nname = \"relay\"\nseed = 3\n[defaults]\nt_end_s = 2.0\n"
                         "step_s = 1e-3\nreference = 0.005\nt_eval_start_s = 1.0\n"
                         "plant = { type = \"mass_spring_damper\", damping_N_s_per_m = 20.0 }\n"
                         "[[run]]\nname = \"relay\"\ncontroller = { type = \"smc1\", K = 1.0 }\n"
                         "[[sweep]]\nname = \"masses\"\nbase = \"relay\"\nsignals = false\n"
                         "grid = { \"plant.mass_kg\" = [0.5, 1.0, 2.0] }\n"
                         "[[tune]]\nname = \"relay\"\ntraining = \"masses\"\n"
                         "variables = [{ key = \"controller.K\", min = 0.6, max = 2.0 }]\n"
                         "objective = { metric = \"max_abs_error\", statistic = \"max\" }\n"
                         "budget = 8\nbatch = 8\n";
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = 2;
  vsclab::tune_study(file, vsclab::make_builtin_catalog(), {}, dir / "out", opt);
  const std::string md = slurp(dir / "out/tuning.md");
  EXPECT_NE(md.find("| scenarios chattering (chatter_frequency_hz found) | 3 | — | 3 | — |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**Chattering**: the tuned design's error has a spectral line "
                    "(chatter_frequency_hz, median "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(" Hz) in 3 of its 3 finished training scenarios (the start's: 3), and the "
                    "command's median total variation is "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("constrain `command_tv_per_s` if it matters"), std::string::npos) << md;
}

TEST(Tuning, CmaesBeatsRandomSearchOnTheSameBudget) {
  const auto cma = tune("tune_msd.toml", scratch("tuning", "cma"), 2);
  // The baseline: the same file with optimizer = "random".
  const auto out = scratch("tuning", "random");
  const auto file = variant("tune_msd.toml", out,
                            {{"optimizer = \"cmaes\"", "optimizer = \"random\""},
                             {"optimizer = \"cmaes\"", "optimizer = \"random\""}});
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.threads = 2;
  const auto r = vsclab::tune_study(file, vsclab::make_builtin_catalog(), {}, out / "res", opt);
  EXPECT_EQ(named(r, "u0").evaluations, named(cma, "u0").evaluations);
  EXPECT_LT(named(cma, "u0").objective, named(r, "u0").objective);
}

TEST(Tuning, AnInfeasibleStartReachesTheConstrainedOptimum) {
  const auto out = scratch("tuning", "constrained");
  const auto o = tune("tune_msd.toml", out, 2);
  const auto& t = named(o, "constrained");
  EXPECT_TRUE(t.feasible);
  // The start, u0 = 2.5 N, violates max |e| <= 2 mm; the optimum is the boundary u0 = 0.8 N.
  // evaluation,batch,controller.u0,mean(max_output),objective,max(max_abs_error),failures,
  // violation,fitness,feasible,best_fitness
  std::istringstream table(slurp(out / "constrained/evaluations.csv"));
  std::string header, first;
  std::getline(table, header);
  std::getline(table, first);
  EXPECT_EQ(first.rfind("0,0,2.5,", 0), 0u) << first;
  EXPECT_EQ(std::regex_search(first, std::regex(",0,[^,]+$")), true) << first;  // infeasible
  // The window's transient residue at t = 1 s moves the boundary up by about 0.4 %.
  EXPECT_NEAR(t.best[0], 0.8, 5e-3);
}

TEST(Tuning, EvaluationsDoNotDependOnTheThreadCount) {
  const auto a = scratch("tuning", "j1"), b = scratch("tuning", "j2");
  tune("tune_pantograph.toml", a, 1);
  tune("tune_pantograph.toml", b, 2);
  EXPECT_FALSE(slurp(a / "vsc2/evaluations.csv").empty());
  EXPECT_EQ(slurp(a / "vsc2/evaluations.csv"), slurp(b / "vsc2/evaluations.csv"));
  EXPECT_EQ(slurp(a / "vsc2/tuned.toml"), slurp(b / "vsc2/tuned.toml"));
}

TEST(Tuning, AResumedTuningGivesTheSameTable) {
  const auto whole = scratch("tuning", "whole"), cut = scratch("tuning", "cut");
  tune("tune_pantograph.toml", whole, 2);
  std::atomic<bool> stop{false};
  std::atomic<std::size_t> runs{0};
  const auto first = tune("tune_pantograph.toml", cut, 2, {}, &stop, [&](std::size_t) {
    if (++runs == 40) stop = true;  // in the second batch of 32 runs
  });
  EXPECT_TRUE(first.interrupted);
  EXPECT_FALSE(std::filesystem::exists(cut / "vsc2/evaluations.csv"));
  std::atomic<std::size_t> again{0};
  const auto second =
      tune("tune_pantograph.toml", cut, 2, {}, nullptr, [&](std::size_t) { ++again; });
  EXPECT_FALSE(second.interrupted);
  EXPECT_LT(again.load(), 64u + 12u - 30u);  // the journal's runs were not simulated again
  EXPECT_EQ(slurp(whole / "vsc2/evaluations.csv"), slurp(cut / "vsc2/evaluations.csv"));
}

TEST(Tuning, TunedStudyRerunsToTheReportedObjective) {
  const auto out = scratch("tuning", "tuned");
  const auto o = tune("tune_pantograph.toml", out, 2);
  const auto& t = named(o, "vsc2");
  const auto catalog = vsclab::make_builtin_catalog();
  const auto ps = vsclab::load_study(t.tuned_file, catalog);
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.quiet = true;
  opt.threads = 2;
  const auto outcome = vsclab::run_study(ps, out / "rerun", opt);
  EXPECT_EQ(vsclab::tuning_objective(t.tuned_file, catalog, "vsc2", outcome), t.objective);
  // and through the command line, unchanged
  EXPECT_EQ(cli("run " + t.tuned_file.string() + " --out " + (out / "cli").string() +
                " --no-plots --quiet -j 2")
                .code,
            0);
}

TEST(Tuning, Nsga2GivesANonDominatedFrontWithItsKnee) {
  const auto dir = scratch("tuning", "nsga2");
  const auto file = variant("tune_pantograph.toml", dir,
                            {{"objective = { metric = \"max_abs_error\", statistic = \"p95\" }",
                              "objective = [{ metric = \"max_abs_error\", statistic = \"p95\" }, "
                              "{ metric = \"command_tv_per_s\", statistic = \"mean\" }]"},
                             {"optimizer = \"cmaes\"", "optimizer = \"nsga2\""},
                             {"budget = 16", "budget = 32"}});
  vsclab::RunOptions opt;
  opt.plots = false;
  opt.threads = 2;
  const auto o = vsclab::tune_study(file, vsclab::make_builtin_catalog(), {}, dir / "out", opt);
  ASSERT_EQ(o.tunes.size(), 1u);
  const auto pareto = csv_rows(dir / "out/vsc2/pareto.csv");
  ASSERT_FALSE(pareto.empty());
  EXPECT_EQ(pareto[0],
            (std::vector<std::string>{"evaluation", "controller.V", "controller.beta",
                                      "p95(max_abs_error)", "mean(command_tv_per_s)", "knee"}));
  std::vector<Terms> front;
  std::set<int> front_rows;
  int knees = 0, knee = -1;
  for (std::size_t r = 1; r < pareto.size(); ++r) {
    const std::vector<std::string>& f = pareto[r];
    ASSERT_EQ(f.size(), 6u) << r;
    front.push_back({std::stod(f[3]), std::stod(f[4])});
    front_rows.insert(std::stoi(f[0]));
    if (f[5] == "1") ++knees, knee = std::stoi(f[0]);
  }
  EXPECT_GE(front.size(), 2u);
  EXPECT_EQ(knees, 1);
  for (const auto& a : front)
    for (const auto& b : front) EXPECT_FALSE(dominates(a, b)) << "a front point dominates another";
  // The same front and knee from every evaluation.
  const auto [expected_rows, expected_knee] = front_and_knee(dir / "out/vsc2/evaluations.csv");
  EXPECT_EQ(front_rows, expected_rows);
  EXPECT_EQ(knee, expected_knee);
}

struct BadTune {
  const char* what;
  const char* from;
  const char* to;
  const char* message;
};

class BadTuneSection : public ::testing::TestWithParam<BadTune> {};

/// `vsclab tune` on `study` with the edit `b`: exit 2 with b's message at file:line:col; returns
/// the output folder given.
std::filesystem::path expect_refused(const std::string& study, const std::string& name,
                                     const BadTune& b) {
  const auto dir = scratch("tuning", name);
  const auto file = variant(study, dir, {{b.from, b.to}});
  const auto r = cli("tune " + file.string() + " --out " + (dir / "out").string() + " -q");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(file.string() + ":[0-9]+:[0-9]+: "))) << r.out;
  EXPECT_NE(r.out.find(b.message), std::string::npos) << r.out;
  return dir / "out";
}

TEST_P(BadTuneSection, IsRefusedWithExit2AtItsLocation) {
  const BadTune& b = GetParam();
  const auto out = expect_refused("tune_pantograph.toml", std::string("bad_") + b.what, b);
  EXPECT_FALSE(std::filesystem::exists(out / "vsc2/evaluations.csv"));
}

// A bound its parameter does not accept in the second [[tune]] is refused before the first tune
// runs: no evaluation of either is written.
TEST(Tuning, ABadBoundInALaterTuneIsRefusedBeforeTheFirstRuns) {
  const BadTune b{"later_tune", "budget = 16\nbatch = 8\nseed = 2\n",
                  "budget = 16\nbatch = 8\nseed = 2\n\n[[tune]]\nname = \"vsc2_b\"\n"
                  "training = \"train\"\n"
                  "variables = [{ key = \"controller.beta\", min = 0.3, max = 0.95 }]\n"
                  "objective = { metric = \"max_abs_error\", statistic = \"p95\" }\n"
                  "optimizer = \"cmaes\"\nbudget = 16\nbatch = 8\nseed = 3\n",
                  "the bound 0.3 is not a value"};
  const auto out = expect_refused("tune_pantograph.toml", "bad_later_tune", b);
  EXPECT_FALSE(std::filesystem::exists(out / "vsc2/evaluations.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "vsc2/journal"));
  EXPECT_FALSE(std::filesystem::exists(out / "vsc2_b/evaluations.csv"));
}

TEST(Tuning, AdversarialRoundsTrainOnTheWorstScenarioFoundAndStopWithoutAViolation) {
  const auto out = scratch("tuning", "adversarial");
  const auto o = tune("tune_adversarial.toml", out / "a", 2);
  const auto rounds = csv_rows(out / "a/minmax/rounds.csv");
  ASSERT_GE(rounds.size(), 3u) << "at least two rounds";
  const std::vector<std::string> header = {"round",       "controller.u0",
                                           "training",    "objective",
                                           "feasible",    "worst.plant.stiffness_N_per_m",
                                           "robustness",  "violation",
                                           "evaluations", "simulations"};
  ASSERT_EQ(rounds[0], header);
  const std::size_t n = rounds.size() - 1, cap = 4;
  std::size_t simulations = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    const auto& r = rounds[k];
    ASSERT_EQ(r.size(), header.size());
    EXPECT_EQ(r[0], std::to_string(k));
    EXPECT_EQ(std::stoul(r[2]), 3 + k - 1) << "round " << k << ": one scenario more a round";
    const auto training =
        csv_rows(out / "a/minmax" / ("round" + std::to_string(k)) / "training.csv");
    ASSERT_EQ(training.size(), 1 + 3 + k - 1);
    // The violation column is the sign of the robustness.
    EXPECT_EQ(r[7], std::stod(r[6]) < 0 ? "1" : "0");
    simulations += std::stoul(r[9]);
    EXPECT_EQ(std::stoul(r[9]), 64 * std::stoul(r[2]) + 16);
    EXPECT_EQ(r[8], "64");
    if (k == n) break;
    // Every round but the last found a violation, and its worst scenario (the stiffness, as
    // its case resolved it) is the last scenario of the next round's training set.
    EXPECT_EQ(r[7], "1") << "round " << k;
    const auto next =
        csv_rows(out / "a/minmax" / ("round" + std::to_string(k + 1)) / "training.csv");
    EXPECT_EQ(next.back(), (std::vector<std::string>{"added_" + std::to_string(k), r[5]}));
    for (std::size_t s = 1; s < training.size(); ++s) EXPECT_EQ(next[s], training[s]);
  }
  // Here the min-max design of the box meets the specification: the rounds stop before the cap,
  // at a round whose falsification found no violation.
  EXPECT_LT(n, cap);
  EXPECT_EQ(rounds[n][7], "0");
  // That design is near the box's min-max u0 = 0.02/(1/70 + 1/130) = 0.91 N.
  EXPECT_NEAR(std::stod(rounds[n][1]), 0.91, 0.03);
  // Plain tuning at the same number of simulations, on the same fresh draws from the box: the
  // adversarial design's worst case there is smaller.
  const auto& adv = named(o, "minmax");
  const auto& plain = named(o, "plain");
  EXPECT_EQ(plain.evaluations * 3, simulations);
  EXPECT_LT(adv.validation_objective, plain.validation_objective);
  // The same seed, another thread count: the same bytes.
  tune("tune_adversarial.toml", out / "b", 1);
  for (const std::string f : {"rounds.csv", "evaluations.csv", "tuned.toml", "round1/training.csv",
                              "round2/evaluations.csv"})
    EXPECT_EQ(slurp(out / "a/minmax" / f), slurp(out / "b/minmax" / f)) << f;
}

class BadAdversarial : public ::testing::TestWithParam<BadTune> {};

TEST_P(BadAdversarial, IsRefusedWithExit2AtItsLocationAndNothingWritten) {
  const BadTune& b = GetParam();
  EXPECT_FALSE(std::filesystem::exists(
      expect_refused("tune_adversarial.toml", std::string("bad_adversarial_") + b.what, b)));
}

INSTANTIATE_TEST_SUITE_P(
    Tuning, BadAdversarial,
    ::testing::Values(
        BadTune{"unknown_key", "rounds = 4 }", "round = 4 }", "unknown key \"round\""},
        BadTune{"no_rounds", "rounds = 4 }", "rounds = 0 }",
                "rounds = 0 must be an integer in [1, 100]"},
        BadTune{"no_budget", "rounds = 4 }", "rounds = 4, budget = 0 }",
                "budget = 0 must be an integer in [1, 1000000]"},
        BadTune{"not_a_table", "adversarial = { falsify = \"wide\", rounds = 4 }",
                "adversarial = 4", "adversarial = 4 must be a table"},
        BadTune{"no_such_falsify", "falsify = \"wide\", rounds", "falsify = \"wider\", rounds",
                "falsify = \"wider\" must name a [[falsify]] of the study"},
        BadTune{"a_metric", "specification = \"near_reference\"\noptimizer",
                "maximize = \"rms_error\"\noptimizer", "maximises a metric"},
        BadTune{"widened_without_validation",
                "validation = \"wide_validation\"\nwidened_validation = true\nvariables",
                "widened_validation = true\nvariables",
                "widened_validation = true needs a validation sweep"},
        BadTune{"other_distributions", "widened_validation = true\nvariables", "variables",
                "draws its random keys from other distributions"},
        // The falsifier's box reaches a stiffness the plant refuses (its 4 draws do not).
        BadTune{"box_outside_the_range", "uniform = [70.0, 130.0]", "uniform = [-1.0, 130.0]",
                "reaches values the base run \"open_loop\" does not accept"}),
    [](const auto& info) { return std::string(info.param.what); });

INSTANTIATE_TEST_SUITE_P(
    Tuning, BadTuneSection,
    ::testing::Values(
        BadTune{"unknown_key", "budget = 16", "budgets = 16", "unknown key \"budgets\""},
        BadTune{"reversed", "min = 100.0, max = 5000.0", "min = 5000.0, max = 100.0",
                "must satisfy min < max"},
        BadTune{"not_a_number", "key = \"controller.beta\"", "key = \"sensor.noise\"",
                "must be a real or integer parameter"},
        BadTune{"no_such_key", "key = \"controller.beta\"", "key = \"controller.gamma\"",
                "the run has no such key"},
        BadTune{"no_training_sweep", "training = \"train\"", "training = \"none\"",
                "must name a [[sweep]] of the study"},
        BadTune{"empty_training_set", "draws = 4", "draws = 0",
                "draws = 0 must be an integer in [1, 100000]"},
        BadTune{"unknown_optimizer", "optimizer = \"cmaes\"", "optimizer = \"cmaez\"",
                "is not an optimizer (did you mean \"cmaes\"?)"},
        BadTune{"unknown_metric", "metric = \"max_abs_error\"", "metric = \"max_abs_eror\"",
                "is not a metric"},
        BadTune{"bound_out_of_range", "min = 0.51", "min = 0.3", "the bound 0.3 is not a value"},
        BadTune{"same_seed", "seed = 99\n", "seed = 11\n", "draws with the training sweep's seed"},
        BadTune{"bad_statistic", "statistic = \"p95\"", "statistic = \"p995\"",
                "must be mean, median, max, min, pNN"}),
    [](const auto& info) { return std::string(info.param.what); });

}  // namespace
