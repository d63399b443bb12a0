#include "vsclab/core/block.h"

#include <algorithm>

#include "vsclab/core/controller.h"
#include "vsclab/core/error.h"
#include "vsclab/core/signal_sink.h"

namespace vsclab {

ContinuousBlock::ContinuousBlock(std::string type_name, int num_states, int num_inputs, int num_outputs,
                                 bool direct_feedthrough)
    : type_name_(std::move(type_name)),
      num_states_(num_states),
      num_inputs_(num_inputs),
      num_outputs_(num_outputs),
      feedthrough_(direct_feedthrough) {
  if (num_states < 0 || num_inputs < 1 || num_outputs < 1)
    throw ConfigError(type_name_ + ": a block needs >= 0 states, >= 1 input and >= 1 output");
}

ContinuousBlock::~ContinuousBlock() = default;

std::vector<std::string> ContinuousBlock::state_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < num_states_; ++i) out.push_back("x" + std::to_string(i));
  return out;
}

void ContinuousBlock::do_initial_state(Span x0) const { std::fill(x0.begin(), x0.end(), 0.0); }

Controller::Controller(std::string type_name, int num_inputs, int num_outputs, int memory_size, int num_states)
    : type_name_(std::move(type_name)),
      num_inputs_(num_inputs),
      num_outputs_(num_outputs),
      memory_size_(memory_size),
      num_states_(num_states) {
  if (num_inputs < 1 || num_outputs < 1 || memory_size < 0 || num_states < 0)
    throw ConfigError(type_name_ + ": a controller needs >= 1 input, >= 1 output, >= 0 memory and states");
}

Controller::~Controller() = default;

std::vector<std::string> Controller::memory_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < memory_size_; ++i) out.push_back("m" + std::to_string(i));
  return out;
}

std::vector<std::string> Controller::state_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < num_states_; ++i) out.push_back("x" + std::to_string(i));
  return out;
}

void Controller::do_derivatives(double, ConstSpan, ConstSpan, ConstSpan, ConstSpan, Span dx) const {
  std::fill(dx.begin(), dx.end(), 0.0);
}

SignalSink::~SignalSink() = default;

}  // namespace vsclab
