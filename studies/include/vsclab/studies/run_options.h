#pragma once
/// \file run_options.h
/// How run_study (runner.h) runs a study: threads, processes, output on the terminal,
/// resumption and cancellation.

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "vsclab/core/signal_sink.h"

namespace vsclab {

class CaseTransport;

struct RunOptions {
  bool plots = true;   ///< run gnuplot on the figure scripts
  bool quiet = false;  ///< no per-run lines on stdout
  /// A live progress line on stderr (the CLI: when stderr is a terminal and not --quiet).
  bool progress = false;
  int threads = 1;     ///< worker threads; 0: one per hardware thread
  bool fresh = false;  ///< ignore a journal left by an interrupted run of the study in the folder
  /// Step the sweep cases that qualify W at a time in SIMD lanes (ensemble.h: cases without
  /// signals whose chains share a shape and time grid); their results are the bits of their
  /// scalar runs. false (`--no-ensemble`): every case on its own.
  bool ensemble = true;
  /// Processes to share the runs with (nullptr: this one only).
  CaseTransport* transport = nullptr;
  /// Called (from a worker thread, serialised) after each run this process completes, with the
  /// number completed so far. For tests and front ends.
  std::function<void(std::size_t)> on_run_done = nullptr;
  /// Called (from a worker thread) before run `run` (an index into the study's runs) that
  /// writes signals starts, with the sink of its CSV file: a sink to use instead, which passes
  /// the rows on to `csv` (nullptr: the file alone). The Python module keeps the rows in memory
  /// this way. Calls for different runs may overlap.
  std::function<std::unique_ptr<SignalSink>(std::size_t run, SignalSink* csv)> wrap_sink = nullptr;
  /// `vsclab tune` (tuning.h): called after each batch of designs of a [[tune]], from the
  /// calling thread, with the tune's name, the evaluations done, the evaluations planned and the
  /// best fitness so far. For front ends (the Python module's progress callback).
  std::function<void(const std::string& tune, std::size_t done, std::size_t total, double best)>
      on_tune_batch = nullptr;
  /// When this becomes true (e.g. from a SIGINT handler) the current run stops, its partial
  /// files are removed, no further run starts and no summary, report or figure is written.
  const std::atomic<bool>* cancel = nullptr;
  /// A section for the report (`vsclab run`: the predicted chattering of a study with an
  /// [analysis] table), "" for none.
  std::string report_predictions{};
};

}  // namespace vsclab
