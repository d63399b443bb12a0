#pragma once
/// \file stop_signals.h
/// (private to vsclab_studies) How a command of the program stops cleanly: SIGINT and SIGTERM
/// set a flag that the running study, tuning or search reads (RunOptions::cancel) between cases;
/// it then writes what is complete and returns "interrupted" (exit 130). A second signal kills
/// the process as usual (the handler is installed with SA_RESETHAND).

#include <atomic>

namespace vsclab {

/// Clears the flag, installs the handlers and returns the flag for RunOptions::cancel.
const std::atomic<bool>* install_stop_signals();

}  // namespace vsclab
