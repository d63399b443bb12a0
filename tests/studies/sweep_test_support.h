#pragma once
/// \file sweep_test_support.h
/// Helpers of the sweep tests (test_sweeps.cpp, test_sweep_runs.cpp): the Monte-Carlo study
/// they load, loading it as "mc.toml", quiet run options and a scratch folder.

#include <filesystem>
#include <string>
#include <vector>

#include "cli_support.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/run_options.h"
#include "vsclab/studies/study.h"

namespace vsclab_test {

inline std::filesystem::path sweep_scratch(const std::string& what) {
  return scratch("sweep", what);
}

/// Two controllers on the pantograph, 3 speeds × 5 random catenaries each, Test 3's noise with
/// a random seed: 30 cases of 0.3 s, plus the two base runs (which write signals).
inline std::string sweep_study(double t_end_s = 0.3, const std::string& extra_sweep_keys = "") {
  return "[study]\nname = \"mc\"\nseed = 11\n"
         "[defaults]\nt_end_s = " +
         std::to_string(t_end_s) +
         "\nstep_s = 1e-4\nreference = 100.0\nt_eval_start_s = 0.1\n"
         "decimation = 50\n"
         "plant = { type = \"pantograph\", t_ramp_s = 0.0 }\nsaturation = { upper = 0.0 }\n"
         "sensor = { noise = \"uniform\", amplitude = 2.0, noise_period_s = 1e-3, seed = 1 }\n"
         "[[run]]\nname = \"vsc2\"\nfilters = [{ type = \"integrator\" }]\ncontroller = { type = "
         "\"vsc2\", V = 500.0, beta = 0.52 }\n"
         "[[run]]\nname = \"smc1\"\ncontroller = { type = \"smc1\", K = 50.0, phi = 3.0, u0 = "
         "-40.0 }\n"
         "[[sweep]]\nname = \"robust\"\nbases = [\"vsc2\", \"smc1\"]\ndraws = 5\nsignals = "
         "false\nallow_failures = true\n" +
         extra_sweep_keys +
         "[sweep.grid]\n\"plant.v_max_m_s\" = [30.0, 60.0, 90.0]\n"
         "[sweep.random]\n"
         "\"plant.kc0_N_per_m\" = { uniform_rel = 0.2, group = \"stiffness\" }\n"
         "\"plant.kc1_N_per_m\" = { uniform_rel = 0.2, group = \"stiffness\" }\n"
         "\"plant.mc0_kg\" = { uniform_rel = 0.2 }\n"
         "\"sensor.seed\" = { integers = [1, 1000000] }\n"
         "[[figure]]\nname = \"map\"\nkind = \"sweep_map\"\nsweep = \"robust\"\nx = "
         "\"plant.v_max_m_s\"\nx_scale = 3.6\n"
         "y = \"max_abs_error\"\n"
         "[[figure]]\nname = \"box\"\nkind = \"sweep_box\"\nsweep = \"robust\"\ny = \"rms_error\"\n"
         "[report]\nmetrics = [\"max_abs_error\", \"rms_error\"]\n";
}

/// The study of `text`, named "mc.toml", with the built-in catalog and the `--set` overrides
/// `sets`.
inline vsclab::PreparedStudy load_mc(const std::string& text,
                                     const std::vector<std::string>& sets = {}) {
  return vsclab::load_study_text(text, "mc.toml", vsclab::builtin_catalog(), sets);
}

/// Without plots or progress, on `threads` threads.
inline vsclab::RunOptions options(int threads) {
  vsclab::RunOptions o;
  o.plots = false;
  o.quiet = true;
  o.threads = threads;
  return o;
}

}  // namespace vsclab_test
