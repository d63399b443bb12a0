#pragma once
// The Pareto front and knee of an nsga2 tune computed again from its evaluations.csv, for the
// tests that compare them with pareto.csv (test_tuning.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../test_constants.h"
#include "cli_support.h"

namespace vsclab_test {

using Terms = std::array<double, 2>;

inline bool dominates(const Terms& a, const Terms& b) {
  return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
}

/// The front and its knee computed again from an nsga2 tune's evaluations.csv with two terms:
/// the feasible designs no other feasible one dominates (a repeated design once), and the one
/// nearest the ideal point with each term scaled to [0, 1] over the front (docs/tuning.md).
inline std::pair<std::set<int>, int> front_and_knee(const std::filesystem::path& evaluations) {
  const auto rows_of_file = csv_rows(evaluations);
  EXPECT_FALSE(rows_of_file.empty());
  if (rows_of_file.empty()) return {};
  const std::vector<std::string>& header = rows_of_file[0];
  EXPECT_EQ(header.at(4), "p95(max_abs_error)");
  EXPECT_EQ(header.at(5), "mean(command_tv_per_s)");
  EXPECT_EQ(header.at(12), "feasible");
  std::vector<std::pair<int, Terms>> feasible, front;
  for (std::size_t r = 1; r < rows_of_file.size(); ++r) {
    const std::vector<std::string>& f = rows_of_file[r];
    if (f.at(12) == "1") feasible.push_back({std::stoi(f[0]), {std::stod(f[4]), std::stod(f[5])}});
  }
  EXPECT_FALSE(feasible.empty());
  for (const auto& [i, a] : feasible) {
    bool out = false;
    for (const auto& [j, b] : feasible) out = out || dominates(b, a);
    for (const auto& [j, b] : front) out = out || b == a;
    if (!out) front.push_back({i, a});
  }
  std::set<int> rows;
  Terms lo{vsclab_test::kInf, vsclab_test::kInf}, hi{-lo[0], -lo[1]};
  for (const auto& [i, a] : front) {
    rows.insert(i);
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], a[k]), hi[k] = std::max(hi[k], a[k]);
  }
  int knee = -1;
  double best = vsclab_test::kInf;
  for (const auto& [i, a] : front) {
    double d2 = 0.0;
    for (int k = 0; k < 2; ++k) {
      const double z = hi[k] > lo[k] ? (a[k] - lo[k]) / (hi[k] - lo[k]) : 0.0;
      d2 += z * z;
    }
    if (d2 < best) best = d2, knee = i;
  }
  return {rows, knee};
}

}  // namespace vsclab_test
