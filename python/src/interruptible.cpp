#include "interruptible.h"

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace py = pybind11;

namespace vsclab::python {
namespace {

/// A Python exception taken out of the interpreter's error indicator, to raise later.
class PendingError {
 public:
  bool set() const { return type_ != nullptr; }
  /// Takes the current Python error (the GIL held), unless one is already kept.
  void fetch() {
    if (set()) {
      PyErr_Clear();
      return;
    }
    PyErr_Fetch(&type_, &value_, &trace_);
  }
  /// Restores it and throws it as error_already_set (the GIL held).
  [[noreturn]] void raise() {
    PyErr_Restore(type_, value_, trace_);
    type_ = value_ = trace_ = nullptr;
    throw py::error_already_set();
  }

 private:
  PyObject *type_ = nullptr, *value_ = nullptr, *trace_ = nullptr;
};

/// Runs `poll` and Python's signal handlers (the GIL held); keeps what they raise.
void check(const std::function<void()>& poll, PendingError& pending, std::atomic<bool>& cancel) {
  if (PyErr_CheckSignals() != 0) {
    pending.fetch();
    cancel = true;
  }
  if (!poll || pending.set()) return;
  try {
    poll();
  } catch (py::error_already_set& e) {
    e.restore();
    pending.fetch();
    cancel = true;
  } catch (const std::exception& e) {  // e.g. a cast of the callback's arguments
    PyErr_SetString(PyExc_RuntimeError, e.what());
    pending.fetch();
    cancel = true;
  }
}

}  // namespace

void run_interruptible(const std::function<void()>& work, std::atomic<bool>& cancel,
                       const std::function<void()>& poll) {
  std::exception_ptr error;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  PendingError pending;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        error = std::current_exception();
      }
      {
        const std::lock_guard<std::mutex> lock(m);
        done = true;
      }
      cv.notify_all();
    });
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(m);
        if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      }
      py::gil_scoped_acquire acquire;
      check(poll, pending, cancel);
    }
    worker.join();
  }
  if (pending.set()) pending.raise();
  if (poll) poll();  // what the work reported after the last check
  if (error) std::rethrow_exception(error);
}

}  // namespace vsclab::python
