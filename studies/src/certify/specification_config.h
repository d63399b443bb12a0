#pragma once
/// \file specification_config.h
/// The `[[specification]]` tables of a study file (private to vsclab_studies): each a name, a
/// conjunction of metric bounds (`require`), the certificates' β and the sweeps it is checked on.
/// docs/certificates.md documents the table.

#include <cstddef>
#include <vector>

#include "vsclab/studies/study_config.h"

namespace vsclab::loader {
class StudyFile;
class TableReader;

/// Reads and validates every [[specification]] of `file` against the loaded study `ps` (its
/// sweeps and their cases' metrics). Throws ConfigError at file:line:col with the key, value and
/// rule.
std::vector<Specification> read_specifications(const StudyFile& file, const PreparedStudy& ps);

/// The required key `specification` of the table `g` reads: a [[specification]] of `ps`
/// checked on the sweep `sc` (a [[falsify]]'s, a sweep_grid figure's). Returns its index in
/// ps.study.specifications; throws ConfigError at the key for an unknown name (with the
/// specifications) or one not checked on `sc` (with its sweeps).
std::size_t read_specification_on(const TableReader& g, const PreparedStudy& ps,
                                  const SweepConfig& sc);

}  // namespace vsclab::loader
