#include "vsclab/core/block.h"

#include <algorithm>

#include "numbered_names.h"
#include "vsclab/core/error.h"

namespace vsclab {

ContinuousBlock::ContinuousBlock(std::string type_name, int num_states, int num_inputs,
                                 int num_outputs, bool direct_feedthrough)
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
  return detail::numbered_names("x", num_states_);
}

void ContinuousBlock::do_initial_state(Span x0) const { std::fill(x0.begin(), x0.end(), 0.0); }

void ContinuousBlock::do_evaluate(double t, const double* x, const double* u, double* y,
                                  double* dx) const {
  const ConstSpan xs(x, static_cast<std::size_t>(num_states_)),
      us(u, static_cast<std::size_t>(num_inputs_));
  if (y) do_output(t, xs, us, Span(y, static_cast<std::size_t>(num_outputs_)));
  if (dx) do_derivatives(t, xs, us, Span(dx, static_cast<std::size_t>(num_states_)));
}

}  // namespace vsclab
