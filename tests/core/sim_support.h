#pragma once
// Helpers of the simulator tests (test_simulator*.cpp, test_loop.cpp): a sink that keeps the rows,
// run settings, a run that must succeed, and the message of a ConfigError.

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsclab/core/error.h"
#include "vsclab/core/simulator.h"

namespace vsclab {

/// Keeps every recorded row in memory.
class MemorySink final : public SignalSink {
 public:
  void begin(const std::vector<std::string>& c) override {
    columns = c;
    rows.clear();
    ++begins;
  }
  void row(ConstSpan v) override { rows.emplace_back(v.begin(), v.end()); }
  void end() override { ++ends; }

  std::size_t index(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::out_of_range("no column " + name);
    return static_cast<std::size_t>(it - columns.begin());
  }
  std::vector<double> column(const std::string& name) const {
    const std::size_t i = index(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(r[i]);
    return out;
  }

  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  int begins = 0, ends = 0;
};

inline RunSettings settings(double t_end, double h, const std::string& stepper = "rk4") {
  RunSettings s;
  s.t_end_s = t_end;
  s.step_s = h;
  s.stepper = stepper;
  return s;
}

/// Runs and returns the recorded rows; fails the test if the run did not succeed.
inline MemorySink run_ok(const Simulator& sim, RunResult* result = nullptr) {
  MemorySink sink;
  const RunResult r = sim.run(&sink);
  EXPECT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(sink.begins, 1);
  EXPECT_EQ(sink.ends, 1);
  if (result) *result = r;
  return sink;
}

template <class F>
std::string config_error_message(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return {};
}

inline bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace vsclab
