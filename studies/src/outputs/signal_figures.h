#pragma once
/// \file signal_figures.h
/// The gnuplot scripts (and data) of the figures drawn from the signals runs record (private to
/// vsclab_studies): kind "time", signals against time with their optional low-passed copies,
/// and kind "phase", one signal against another with an optional straight line.

#include <string>
#include <utility>
#include <vector>

#include "vsclab/studies/outcome.h"
#include "vsclab/studies/study.h"

namespace vsclab {

/// The first-order low-pass y' = (x − y)/τ of the recorded (t_k, x_k), with x held over
/// [t_k, t_{k+1}) as the loop holds its command, integrated exactly:
/// y_{k+1} = y_k + (1 − e^{−(t_{k+1} − t_k)/τ}) (x_k − y_k), y_0 = x_0.
std::vector<double> first_order_lowpass(const std::vector<std::pair<double, double>>& series,
                                        double tau_s);

/// The script of a time figure; with `lowpass`, the upper panel also draws the low-passed
/// copies from figures/<name>.dat (lowpass_data).
std::string time_script(const FigureConfig& f);

/// figures/<name>.dat of a time figure with `lowpass`: one block per run of the figure (gnuplot
/// index i is f.runs[i]) with t and the low-passed copy of each `lowpass` signal, from the
/// (t, value) the run captured (RunOutcome::series).
std::string lowpass_data(const FigureConfig& f, const Study& st, const StudyOutcome& outcome);

/// The script of a phase portrait: `y` against `x` from each run's CSV, and `line` if set.
std::string phase_script(const FigureConfig& f);

}  // namespace vsclab
