#pragma once
/// \file figures.h
/// Figures of a study as gnuplot scripts (and data, for Bode plots) under <out>/figures/, and
/// PNGs when gnuplot is available and plotting is asked for.
///  - kind "time": chosen signals of chosen runs against time, with an optional lower panel
///    and first-order low-passed copies of signals (figures/<name>.dat).
///  - kind "phase": one recorded signal against another (a phase portrait), with an optional
///    straight line such as a sliding surface.
///  - kind "bode": magnitude (dB) and phase (deg) of blocks of a run in series, from their
///    linearisation (core/linearize.h).
///  - kinds "sweep_map", "sweep_box" and "sweep_grid": statistics of a sweep's results
///    (write_sweep_figures).

#include <filesystem>
#include <string>
#include <vector>

#include "vsclab/studies/outcome.h"
#include "vsclab/studies/study.h"

namespace vsclab {

/// The figures of kinds "time", "phase" and "bode"; the low-passed curves of time figures come
/// from the signals the runs captured (`outcome`). Returns the PNG files produced, relative to
/// `out`.
std::vector<std::string> write_figures(const PreparedStudy& study, const StudyOutcome& outcome,
                                       const std::filesystem::path& out, bool plot);

/// Log-log figures of the convergence tables that name a `figure`; returns the PNGs made.
std::vector<std::string> write_convergence_figures(const PreparedStudy& study,
                                                   const StudyOutcome& outcome,
                                                   const std::filesystem::path& out, bool plot);

/// Figures of sweep results (kinds sweep_map, sweep_box and sweep_grid); returns the PNGs made.
///  - sweep_map: for each base run, the median of metric `y` against key `x` (scaled by
///    x_scale), with the 5–95 % band of the cases at each x value: e.g. the regulation band
///    against train speed per controller, a resonance map.
///  - sweep_box: one box per base run: 25–75 % box, 5–95 % whiskers, the median.
///  - sweep_grid: a metric over two grid keys of one base as a colour map, each cell reduced
///    over its cases by a statistic, with a specification's pass/fail region
///    (outputs/sweep_grid_figure.h): a robustness map.
std::vector<std::string> write_sweep_figures(const PreparedStudy& study,
                                             const StudyOutcome& outcome,
                                             const std::filesystem::path& out, bool plot);

/// Bode data of blocks of a loop in series: rows of [ω, |G| dB, ∠G deg (unwrapped)].
std::vector<std::array<double, 3>> bode_data(const ClosedLoop& loop,
                                             const std::vector<std::string>& blocks,
                                             double omega_min, double omega_max, int points);

}  // namespace vsclab
