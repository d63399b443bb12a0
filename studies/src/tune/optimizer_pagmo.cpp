// pagmo2 behind the Optimizer interface (optimizer.h). pagmo's algorithms evaluate the designs
// of a generation inside evolve(), one fitness() call at a time; to hand the execution layer a
// whole batch, each step runs the generation twice: first on copies of the algorithm and the
// population (which carry the algorithm's random state and memory), recording the designs it
// asks for and answering 0; then, once that batch has been evaluated, for real, answering from
// the batch's values. The algorithms used sample a generation from the state at its start, so the
// second pass asks for the same designs; one it did not foresee is evaluated alone (still
// correct, only less parallel). pagmo is private to this file.
#include <map>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>

#include "tune/optimizer.h"

namespace vsclab {
namespace {

using pagmo::vector_double;

/// What the problem's fitness() answers from: the recording pass, or the batch's values.
struct Answers {
  bool recording = false;
  Designs asked;
  std::map<vector_double, vector_double> known;
  const BatchEvaluator* evaluate = nullptr;
  std::size_t objectives = 1;
};

/// The pagmo problem: the unit cube, its fitness from Answers.
struct CubeProblem {
  std::shared_ptr<Answers> answers;
  std::size_t dimension = 1;

  vector_double fitness(const vector_double& x) const {
    Answers& a = *answers;
    if (a.recording) {
      a.asked.push_back(x);
      return vector_double(a.objectives, 0.0);
    }
    if (auto it = a.known.find(x); it != a.known.end()) return it->second;
    const vector_double f = (*a.evaluate)(Designs{x}).at(0);  // not foreseen: alone
    a.known.emplace(x, f);
    return f;
  }
  std::pair<vector_double, vector_double> get_bounds() const {
    return {vector_double(dimension, 0.0), vector_double(dimension, 1.0)};
  }
  vector_double::size_type get_nobj() const { return answers->objectives; }
};

pagmo::algorithm make_algorithm(const OptimizerSpec& s) {
  const auto seed = static_cast<unsigned>(s.seed & 0xffffffffu);
  // One generation per evolve(); memory keeps the adapted state between calls; tolerances 0:
  // the budget ends the search, not a convergence test.
  if (s.name == "cmaes")
    return pagmo::algorithm{pagmo::cmaes(1, -1, -1, -1, -1, 0.5, 0.0, 0.0, true, true, seed)};
  if (s.name == "de") return pagmo::algorithm{pagmo::de(1, 0.8, 0.9, 2u, 0.0, 0.0, seed)};
  if (s.name == "pso")
    return pagmo::algorithm{pagmo::pso(1, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed)};
  if (s.name == "nsga2") return pagmo::algorithm{pagmo::nsga2(1, 0.95, 10.0, 0.01, 50.0, seed)};
  throw std::logic_error("vsclab: no such pagmo optimizer: " + s.name);
}

class PagmoOptimizer final : public Optimizer {
 public:
  explicit PagmoOptimizer(const OptimizerSpec& spec)
      : spec_(spec),
        answers_(std::make_shared<Answers>(Answers{false, {}, {}, nullptr, spec.objectives})),
        algorithm_(make_algorithm(spec)),
        population_(pagmo::problem{CubeProblem{answers_, spec.dimension}}, 0u,
                    static_cast<unsigned>(spec.seed & 0xffffffffu)) {}

  bool step(const BatchEvaluator& evaluate) override {
    answers_->evaluate = &evaluate;
    if (population_.size() == 0) {  // the first batch seeds the population
      const Designs xs = first_batch(spec_);
      const Designs fs = evaluate(xs);
      for (std::size_t i = 0; i < xs.size(); ++i) population_.push_back(xs[i], fs[i]);
      return true;
    }
    answers_->recording = true;
    answers_->asked.clear();
    {
      const pagmo::algorithm trial = algorithm_;  // its random state and memory, copied
      trial.evolve(population_);
    }
    answers_->recording = false;
    if (answers_->asked.empty()) return false;  // the algorithm stopped by itself
    const Designs fs = evaluate(answers_->asked);
    answers_->known.clear();
    for (std::size_t i = 0; i < fs.size(); ++i) answers_->known.emplace(answers_->asked[i], fs[i]);
    population_ = algorithm_.evolve(population_);
    answers_->known.clear();
    return true;
  }

 private:
  OptimizerSpec spec_;
  std::shared_ptr<Answers> answers_;
  pagmo::algorithm algorithm_;
  pagmo::population population_;
};

}  // namespace

std::unique_ptr<Optimizer> make_pagmo_optimizer(const OptimizerSpec& spec) {
  return std::make_unique<PagmoOptimizer>(spec);
}

}  // namespace vsclab
