#pragma once
/// \file optimizer.h
/// The optimizer behind a tuning (private to vsclab_studies): one small interface, so that
/// another library (NLopt, ...) can be added next to pagmo2 (optimizer_pagmo.cpp) and the
/// random-search baseline (optimizer.cpp). Designs are points of the unit cube [0, 1]^n (the
/// tuning maps them to the variables' bounds and scales); values are minimised.
///
/// An optimizer proposes its designs a batch at a time — a population, so that the execution
/// layer runs the batch's scenarios in parallel — and is told their values before it proposes
/// the next batch. Its proposals depend only on its seed and on the values it was told, so a
/// tuning replayed on recorded values (a resumed one) proposes the same designs.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vsclab {

/// A batch of designs and, in the same order, their values (one per objective).
using Designs = std::vector<std::vector<double>>;
/// Evaluates a batch of designs: what an optimizer is "told".
using BatchEvaluator = std::function<Designs(const Designs&)>;

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  /// Proposes the next batch, has `evaluate` tell its values and updates the optimizer's state.
  /// (pagmo's algorithms evaluate inside a generation, hence the callback; `evaluate` may be
  /// called again for a single design the batch did not foresee.) False when the optimizer has
  /// nothing more to propose.
  virtual bool step(const BatchEvaluator& evaluate) = 0;
};

struct OptimizerSpec {
  std::string name;  ///< cmaes | de | pso | nsga2 | random
  std::size_t dimension = 1, objectives = 1, batch = 8;
  std::uint64_t seed = 0;
  std::vector<double> start;  ///< the first design of the first batch (unit cube)
};

/// The first batch of every optimizer: `start`, then batch − 1 uniform draws of the cube
/// (counter-based: a function of the seed and the design's index only).
Designs first_batch(const OptimizerSpec& spec);

/// The optimizer `spec.name`.
std::unique_ptr<Optimizer> make_optimizer(const OptimizerSpec& spec);

/// pagmo2's cmaes, de, pso or nsga2 (optimizer_pagmo.cpp).
std::unique_ptr<Optimizer> make_pagmo_optimizer(const OptimizerSpec& spec);

}  // namespace vsclab
