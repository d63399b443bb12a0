#pragma once
/// \file sweep_grid_figure.h
/// The sweep_grid figure (private to vsclab_studies): a metric over two grid keys of a sweep as
/// a colour map, one cell per pair of their values, reduced over the cell's cases (the random
/// draws and the other grid keys' values) by a statistic; with a specification, the cells where
/// a case violates it are hatched and the border of the region where every case meets it is
/// drawn. With the largest band over the other uncertain keys and the specification "band ≤ 5 N,
/// no contact loss", it is a robustness map of a design.

#include <string>
#include <vector>

#include "vsclab/studies/outcome.h"
#include "vsclab/studies/study.h"

namespace vsclab {

/// One cell of a sweep_grid: the cases of the base at one (x, y) grid point.
struct GridCell {
  double x = 0.0, y = 0.0;               ///< the scaled key values at its centre
  double x_low = 0.0, x_high = 0.0;      ///< its extent: half-way to the neighbouring values,
  double y_low = 0.0, y_high = 0.0;      ///< and as far again at the ends
  double z = 0.0;                        ///< the statistic of the finite values (NaN: none)
  std::size_t finite = 0, failures = 0;  ///< cases with a finite value; cases that failed
  std::size_t violations = 0;            ///< cases that violate the specification
};

/// The cells of figure `f` (kind sweep_grid) on sweep `sc`, row-major over y then x; `nx`
/// receives the number of x values.
std::vector<GridCell> sweep_grid_cells(const FigureConfig& f, const SweepConfig& sc,
                                       const Study& st, const StudyOutcome& outcome,
                                       std::size_t& nx);

/// figures/<name>.dat and the script of `f` after its preamble. The data holds three gnuplot
/// blocks: every cell, the violating cells, and the border segments between cells that meet
/// the specification and cells that violate it.
struct GridFigureFiles {
  std::string data, script;
};
GridFigureFiles sweep_grid_files(const FigureConfig& f, const PreparedStudy& ps,
                                 const std::vector<GridCell>& cells, std::size_t nx);

}  // namespace vsclab
