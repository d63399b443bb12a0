#pragma once
/// \file interruptible.h
/// Running C++ work from Python without holding the GIL, interruptible by Ctrl-C.

#include <atomic>
#include <functional>

namespace vsclab::python {

/// Runs `work` on a worker thread while the calling thread releases the GIL. Every 50 ms the
/// calling thread takes the GIL back briefly, runs Python's signal handlers
/// (PyErr_CheckSignals: Ctrl-C raises KeyboardInterrupt there) and then `poll` (e.g. to hand
/// progress to a Python callback). When either raises, `cancel` is set — the project's
/// cancellation flag (RunOptions::cancel), which stops the study cleanly — the work is waited
/// for, and the Python exception is raised (py::error_already_set). Otherwise a C++ exception of
/// `work` is rethrown on the calling thread. `poll` runs once more after `work` ends. Must be
/// called with the GIL held.
void run_interruptible(const std::function<void()>& work, std::atomic<bool>& cancel,
                       const std::function<void()>& poll = nullptr);

}  // namespace vsclab::python
