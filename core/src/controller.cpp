#include "vsclab/core/controller.h"

#include <algorithm>

#include "numbered_names.h"
#include "vsclab/core/error.h"

namespace vsclab {

Controller::Controller(std::string type_name, int num_inputs, int num_outputs, int memory_size,
                       int num_states, ControllerInput input)
    : type_name_(std::move(type_name)),
      num_inputs_(num_inputs),
      num_outputs_(num_outputs),
      memory_size_(memory_size),
      num_states_(num_states),
      input_(input) {
  if (num_inputs < 1 || num_outputs < 1 || memory_size < 0 || num_states < 0)
    throw ConfigError(type_name_ +
                      ": a controller needs >= 1 input, >= 1 output, >= 0 memory and states");
}

Controller::~Controller() = default;

std::vector<std::string> Controller::memory_names() const {
  return detail::numbered_names("m", memory_size_);
}

std::vector<std::string> Controller::state_names() const {
  return detail::numbered_names("x", num_states_);
}

void Controller::do_derivatives(double, ConstSpan, ConstSpan, ConstSpan, ConstSpan, Span dx) const {
  std::fill(dx.begin(), dx.end(), 0.0);
}

}  // namespace vsclab
