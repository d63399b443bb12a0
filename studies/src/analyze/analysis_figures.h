#pragma once
/// \file analysis_figures.h
/// The figures of `vsclab analyze` (private to vsclab_studies), in <out>/figures, each a
/// gnuplot script (.gp) and its data (.dat), always written, and its PNG when gnuplot runs:
///  - nyquist_<run>, for each analysed run that is not a sweep case: W(jω) (with the hold's
///    delay), the locus −1/N(a, ω) over a (one per harmonic-balance solution's ω when N depends
///    on ω), the harmonic-balance solutions marked where they meet, and W(jΩ) at the LPRS
///    frequency Ω for a relay. The box is centred on the origin and 2.5 times |W| at the
///    solution nearest the simulated σ's frequency (the orbit the run shows), so a solution far
///    from it may fall outside (its label says so in the key);
///  - predicted_<sweep>, for each single-key sweep with analysed cases (its bases included):
///    the chattering frequency and σ's amplitude against the swept key, predicted as lines (the
///    harmonic-balance solution nearest the simulated frequency, markers filled where its checks
///    pass and open where one fails; the LPRS orbit dashed) and simulated as points (σ's
///    crossings of its mean, half its peak-to-peak), one colour per base. The exact sampled
///    orbits are not drawn: tens of them often coexist, and which one a run reaches depends on
///    its initial state (the table lists the one nearest the simulation).
///  - long_run, when the relay orbits have long runs (`[analysis] long_run = true`): the
///    deviation from each orbit on its long run (relay_long_run.h) against the time, one curve
///    per analysed run and LPRS orbit.

#include <filesystem>
#include <string>
#include <vector>

#include "analyze/run_analysis.h"
#include "vsclab/studies/study.h"

namespace vsclab {

/// Writes the figures above for the runs of `ps` analysed in `runs` (study order, skipped runs
/// included), on the band and amplitudes searched of `config`; returns the PNGs made (paths
/// relative to `out`). With `plot` false, or without gnuplot on PATH, only the scripts and data
/// are written.
std::vector<std::string> write_analysis_figures(const std::filesystem::path& out,
                                                const PreparedStudy& ps,
                                                const std::vector<RunAnalysis>& runs,
                                                const AnalysisConfig& config, bool plot);

}  // namespace vsclab
