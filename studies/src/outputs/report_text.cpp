#include "outputs/report_text.h"

#include <fmt/format.h>

#include <cmath>

namespace vsclab {

std::string report_number(double v) {
  if (std::isnan(v)) return "—";
  return fmt::format("{:.4g}", v);
}

std::string escape_pipes(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace vsclab
