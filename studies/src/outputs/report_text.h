#pragma once
/// \file report_text.h
/// How report.md writes values (private to vsclab_studies): numbers with 4 significant digits,
/// and text with its pipes escaped so that it stays inside one table cell.

#include <string>

namespace vsclab {

/// `v` with 4 significant digits ("—" for NaN).
std::string report_number(double v);

/// `s` with every '|' written "\|".
std::string escape_pipes(const std::string& s);

}  // namespace vsclab
