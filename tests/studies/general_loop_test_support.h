#pragma once
/// \file general_loop_test_support.h
/// Helpers of the general-loop study tests (test_general_loop.cpp,
/// test_general_loop_studies.cpp): the double-integrator study, a component's real parameter,
/// quiet run options, a scratch folder and a column of a CSV file.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "vsclab/studies/run_options.h"
#include "vsclab/studies/study.h"

namespace vsclab_test {

/// The double integrator x1' = x2, x2' = u (+ d), y = (x1, x2), from x0 = (1, -2), under smc1 on
/// σ = 1.5 (x1 − r) + (x2 − ṙ); `run_extra` is appended to its only run "r".
inline std::string di_study(const std::string& run_extra, const std::string& defaults_extra = "") {
  return "[study]\nname = \"di\"\n"
         "[defaults]\nt_end_s = 0.2\nstep_s = 1e-3\n"
         "plant = { type = \"double_integrator\", x0 = [1.0, -2.0] }\n"
         "controller = { type = \"smc1\", K = 5.0, u0 = 0.0, surface = { type = \"linear\", c = "
         "[1.5, 1.0] } }\n" +
         defaults_extra + "[[run]]\nname = \"r\"\n" + run_extra;
}

inline double param(const vsclab::ComponentConfig& c, const std::string& key) {
  return std::get<double>(c.params.at(key));
}

inline std::filesystem::path loop_scratch(const std::string& what) { return scratch("loop", what); }

inline vsclab::RunOptions quiet_options() {
  vsclab::RunOptions o;
  o.plots = false;
  o.quiet = true;
  o.threads = 1;
  return o;
}

/// The column `name` of a CSV file, as numbers.
inline std::vector<double> csv_column(const std::filesystem::path& file, const std::string& name) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  const auto col =
      static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  EXPECT_LT(col, header.size()) << name << " in " << line;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t k = 0; k <= col && std::getline(ls, cell, ','); ++k) {
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

}  // namespace vsclab_test
