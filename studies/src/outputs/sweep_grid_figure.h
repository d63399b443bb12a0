#pragma once
/// \file sweep_grid_figure.h
/// The sweep_grid figure (private to vsclab_studies): a metric over two grid keys of a sweep as
/// a colour map, one cell per pair of their values, reduced over the cell's cases (the random
/// draws and the other grid keys' values) by a statistic; with a specification, the cells where
/// a case violates it are hatched and the border of the region where every case meets it is
/// drawn. With the largest band over the other uncertain keys and the specification "band ≤ 5 N,
/// no contact loss", it is a robustness map of a design.

#include <string>

#include "vsclab/studies/outcome.h"
#include "vsclab/studies/study.h"

namespace vsclab {

/// figures/<name>.dat and the script of `f` (kind sweep_grid, on its sweep `sc`) after its
/// preamble. The data holds three gnuplot blocks: every cell (row-major over y then x), the
/// violating cells, and the border segments between cells that meet the specification and
/// cells that violate it.
struct GridFigureFiles {
  std::string data, script;
};
GridFigureFiles sweep_grid_files(const FigureConfig& f, const PreparedStudy& ps,
                                 const SweepConfig& sc, const StudyOutcome& outcome);

}  // namespace vsclab
