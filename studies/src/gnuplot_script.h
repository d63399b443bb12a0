#pragma once
/// \file gnuplot_script.h
/// Writing a figure as a gnuplot script under <out>/figures/ and running gnuplot on it (private
/// to vsclab_studies): what every figure of a study shares — the study's figures, the sweep
/// figures, the convergence and tuning figures.

#include <filesystem>
#include <string>
#include <vector>

namespace vsclab {

/// Line colours, used in turn.
inline constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                          "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f"};

/// `s` as a gnuplot string: in single quotes, a quote doubled.
std::string quoted(const std::string& s);

/// Whether a `gnuplot` program is on PATH.
bool find_gnuplot();

/// Runs `gnuplot script` in `dir`; returns true on success.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& script);

/// The first lines of the script of figure `name`: how to run it, a PNG terminal of `size`
/// ("width,height" in pixels) and the PNG it writes.
std::string script_preamble(const std::string& name, const char* size);

/// Writes figures/<name>.gp and, with gnuplot, makes figures/<name>.png from it (added to
/// `produced`); a failing gnuplot is a warning, not an error: the script stays for the user.
void write_script(const std::filesystem::path& out, const std::string& name,
                  const std::string& script, bool have_gnuplot,
                  std::vector<std::string>& produced);

}  // namespace vsclab
