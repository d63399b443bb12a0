#pragma once
/// \file sampled_law.h
/// (internal) What the computations on the sampled loop (sampled_orbit.h, sampled_shooting.h)
/// need of the law and of σ: a scalar law on σ without continuous states (its sample() is the
/// whole law), and σ of relative degree ≥ 1 (σ_k does not depend on the command it decides).

#include <string>

#include "vsclab/core/analysis/linear_part.h"
#include "vsclab/core/controller.h"
#include "vsclab/core/error.h"

namespace vsclab::analysis::detail {

/// Throws ConfigError naming `what` (the computation) otherwise.
inline void check_sampled_law(const LinearPart& lp, const Controller& law,
                              const std::string& what) {
  if (law.input() != ControllerInput::SlidingVariable || law.num_states() != 0 ||
      law.num_inputs() != 1 || law.num_outputs() != 1)
    throw ConfigError(law.type_name() + ": the " + what +
                      " needs a scalar law on sigma without continuous states");
  if (lp.relative_degree == 0)
    throw ConfigError(what + ": sigma depends directly on the command (relative degree 0)");
}

}  // namespace vsclab::analysis::detail
