#pragma once
/// \file gnuplot.h
/// Writing gnuplot scripts of figures and running gnuplot on them (private to vsclab_studies):
/// the pieces every figure kind shares (figures.cpp, signal_figures.cpp).

#include <filesystem>
#include <string>
#include <vector>

namespace vsclab::gnuplot {

/// `s` as a gnuplot single-quoted string ('' for a quote).
std::string quoted(const std::string& s);

/// The colour of curve `i` of a plot, from a palette of eight that repeats.
const char* color(std::size_t i);

/// True when an executable `gnuplot` is on PATH.
bool available();

/// The first lines of the script of figure `name`: how to run it, a PNG terminal of `size`
/// ("width,height" in pixels) and the PNG it writes.
std::string script_preamble(const std::string& name, const char* size);

/// Runs `gnuplot script` in `dir`; returns true on success.
bool run(const std::filesystem::path& dir, const std::string& script);

/// Writes figures/<name>.gp and, with gnuplot, makes figures/<name>.png from it (added to
/// `produced`); a failing gnuplot is a warning, not an error: the script stays for the user.
void write_script(const std::filesystem::path& out, const std::string& name,
                  const std::string& script, bool have_gnuplot, std::vector<std::string>& produced);

}  // namespace vsclab::gnuplot
