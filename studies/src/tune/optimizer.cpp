#include "tune/optimizer.h"

#include "vsclab/core/counter_random.h"

namespace vsclab {
namespace {

/// Design `index` of a uniform random search: coordinate k from stream k.
std::vector<double> uniform_design(const OptimizerSpec& spec, std::uint64_t index) {
  std::vector<double> x(spec.dimension);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = counter_uniform(spec.seed, k, index);
  return x;
}

/// The baseline: the first batch, then uniform draws of the cube, a batch at a time.
class RandomSearch final : public Optimizer {
 public:
  explicit RandomSearch(OptimizerSpec spec) : spec_(std::move(spec)) {}
  bool step(const BatchEvaluator& evaluate) override {
    Designs batch;
    if (next_ == 0) {
      batch = first_batch(spec_);
    } else {
      for (std::size_t i = 0; i < spec_.batch; ++i)
        batch.push_back(uniform_design(spec_, next_ + i));
    }
    next_ += batch.size();
    evaluate(batch);
    return true;
  }

 private:
  OptimizerSpec spec_;
  std::uint64_t next_ = 0;
};

}  // namespace

Designs first_batch(const OptimizerSpec& spec) {
  Designs out{spec.start};
  for (std::size_t i = 1; i < spec.batch; ++i) out.push_back(uniform_design(spec, i));
  return out;
}

std::unique_ptr<Optimizer> make_optimizer(const OptimizerSpec& spec) {
  if (spec.name == "random") return std::make_unique<RandomSearch>(spec);
  return make_pagmo_optimizer(spec);
}

}  // namespace vsclab
