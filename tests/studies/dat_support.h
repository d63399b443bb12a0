#pragma once
// Reading the gnuplot data files (figures/<name>.dat) that studies write, for the tests.

#include <sstream>
#include <string>
#include <vector>

namespace vsclab_test {

/// The rows of gnuplot index `index` of a .dat file (blocks separated by two blank lines),
/// split at blanks; comment lines dropped.
inline std::vector<std::vector<std::string>> dat_block(const std::string& text, int index) {
  std::vector<std::vector<std::string>> rows;
  int block = 0, blank = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2) ++block;
      continue;
    }
    blank = 0;
    if (line[0] == '#' || block != index) continue;
    std::istringstream fields(line);
    rows.emplace_back();
    for (std::string f; fields >> f;) rows.back().push_back(f);
  }
  return rows;
}

}  // namespace vsclab_test
