#include "vsclab/core/signal_sink.h"

namespace vsclab {

// The key function: SignalSink's vtable and type information are emitted here.
SignalSink::~SignalSink() = default;

}  // namespace vsclab
