#pragma once
/// \file progress.h
/// A live progress line for long studies, on a terminal:
///   robustness: 1234/3000 runs (41 %)  38.2 runs/s  ETA 46 s  3 failed
/// rewritten in place at most every 0.25 s. Disabled (every call a no-op) when not enabled.
/// A tuning counts evaluations instead of runs and adds a note (the best design so far):
///   robust_tuning/vsc2: 36/150 evaluations (24 %)  1.2 evaluations/s  ETA 95 s  best 1.83

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <string>

namespace vsclab {

class Progress {
 public:
  /// `enabled`: typically "stderr is a terminal and not --quiet" (see stderr_is_terminal()).
  /// `done` runs of `total` are already complete (resumed) and do not count in the rate.
  Progress(bool enabled, std::string label, std::size_t total, std::size_t done,
           std::FILE* out = stderr);
  /// What is counted ("runs" unless set), and a text shown at the end of the line.
  void set_unit(std::string unit) { unit_ = std::move(unit); }
  void set_note(std::string note);
  /// One more run finished (failed: it did not finish ok). Thread-safe.
  void step(bool failed);
  /// `n` more finished at once (a batch of evaluations). Thread-safe.
  void advance(std::size_t n);
  /// Clears the line so that other output can be printed; the next step() redraws it.
  void clear();
  /// Prints the final state and a newline.
  void finish();
  bool enabled() const { return enabled_; }
  /// The lock to hold while printing other lines (so they do not mix with the progress line).
  std::mutex& mutex() { return mutex_; }

 private:
  void draw(bool force);
  bool enabled_;
  std::string label_, unit_ = "runs", note_;
  std::size_t total_, done_, resumed_, failed_ = 0;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_;
  bool shown_ = false;
  std::mutex mutex_;
};

/// True if stderr is a terminal.
bool stderr_is_terminal();

}  // namespace vsclab
