#pragma once
/// \file sweep_config.h
/// A `[[sweep]]` table read into its SweepConfig — name, base runs, flags, metrics, grid keys,
/// random keys and their distributions, draws — with the grid's values as the file gives them,
/// before its cases are made (sweep_cases.h).

#include <toml++/toml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "study/study_file.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

struct SweepTable {
  SweepConfig config;  ///< everything but the cases (runs, values, case_base, case_draw)
  std::vector<std::vector<const toml::node*>> grid;  ///< per grid key, its values
  std::vector<std::vector<std::string>> shown;       ///< per grid key, its values as text
  std::string location;                              ///< the [[sweep]] table
  std::string grid_location;                         ///< the grid table ("" without one)
  std::string random_location;                       ///< the random table ("" without one)
  std::size_t draws = 1;     ///< cases per base run and grid point (1 without random keys)
  std::size_t per_base = 0;  ///< cases per base run: grid points × draws
  std::size_t cases = 0;     ///< per_base × base runs

  /// Where the sweep's keys are given: the grid table, or the random table without a grid.
  const std::string& keys_location() const {
    return grid_location.empty() ? random_location : grid_location;
  }
};

/// Reads one [[sweep]] table of `file` (throws ConfigError at the offending key).
SweepTable read_sweep_table(const StudyFile& file, const toml::table& t);

/// Checks each sweep's `select` and `stats` against the metrics of its cases, generic or
/// declared by their plants (known once the cases are built), at the key's location.
void check_sweep_metrics(const StudyFile& file, const PreparedStudy& study);

}  // namespace vsclab::loader
