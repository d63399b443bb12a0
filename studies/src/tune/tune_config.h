#pragma once
/// \file tune_config.h
/// A `[[tune]]` section of a study file as plain values (private to vsclab_studies): the design
/// variables (run keys with bounds, scale and integrality), the training and validation
/// scenario sets (two [[sweep]]s of the file with the same definition and different seeds), the
/// objective and constraints (statistics over the scenarios of metrics), the optimizer, its
/// budget, batch and seed. docs/tuning.md documents the section.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vsclab/studies/study_config.h"

namespace vsclab {

/// A design variable: a real or integer run key of the training sweep's base runs.
struct DesignVariable {
  std::string key;              ///< a run key ("controller.V", "filter1.tau_s")
  double min = 0.0, max = 0.0;  ///< the bounds (min < max; min > 0 on a log scale)
  bool log = false;             ///< searched on a logarithmic scale
  bool integer = false;         ///< rounded to an integer (an integer parameter must be)
  bool integer_param = false;   ///< the parameter itself is an integer (written as one)
  double start = 0.0;           ///< the base run's value (clamped to the bounds): the first design
  std::string location;         ///< where the variable is, for messages
};

/// A statistic over the scenarios of one metric: mean | median | max | min | pNN (the NN-th
/// percentile, linear interpolation) | cvar (the mean of the worst 1 − level fraction).
struct ScenarioStatistic {
  std::string metric, statistic;
  double level = 0.9;    ///< cvar's level; pNN's NN/100
  double weight = 1.0;   ///< objective terms: the weight of the term in their sum
  double bound = 0.0;    ///< constraints: the statistic must be <= bound
  std::string location;  ///< where the term is, for messages
};

/// `adversarial = { falsify = "wide", rounds = 4, budget = 60 }`: min–max tuning. Each round
/// tunes on the training set, then the [[falsify]] section `falsify` (its box, specification,
/// optimizer and batch; its seed + round − 1; `budget` scenarios, default its own) searches for
/// a violation of the round's design; the worst scenario found joins the training set. It stops
/// at the first round without a violation, or after `rounds` rounds.
struct AdversarialConfig {
  std::string falsify;            ///< the [[falsify]] section's name ("" : plain tuning)
  std::size_t falsify_index = 0;  ///< its index among the study's [[falsify]] sections
  std::size_t rounds = 0;         ///< the cap on rounds (>= 1)
  std::size_t budget = 0;         ///< scenarios per falsification (>= 1)
  std::string location;
};

/// A design to compare with the tuned one on the validation set (e.g. a paper's gains).
struct NamedDesign {
  std::string name;
  std::vector<double> values;  ///< per variable (the start's value where the entry has none)
};

struct TuneConfig {
  std::string name, location;
  std::string training, validation;  ///< sweep names (validation "" : none)
  /// The validation sweep draws the training keys from its own distributions (a widened box).
  bool widened_validation = false;
  std::size_t training_sweep = 0, validation_sweep = 0;  ///< indices into Study::sweeps
  /// The base runs of the training sweep the design is set in (`bases`; default: all of them):
  /// their cases are the scenarios (several bases: the design is the same in each).
  std::vector<std::string> bases;
  std::vector<std::size_t> training_runs, validation_runs;  ///< the scenarios (Study::runs)
  std::vector<DesignVariable> variables;
  /// One objective: the weighted sum of its terms; nsga2: every term is an objective.
  std::vector<ScenarioStatistic> objective;
  std::vector<ScenarioStatistic> constraints;
  std::vector<NamedDesign> compare;  ///< `compare = [{ name = "paper", "controller.V" = 3000 }]`
  /// The study's [[specification]]s checked on the validation sweep: their certificates are
  /// reported for each design on it (docs/certificates.md).
  std::vector<Specification> specifications;
  double penalty = 1000.0;  ///< added per unit of constraint violation and per failed scenario
  std::string optimizer = "cmaes";  ///< cmaes | de | pso | nsga2 | random
  std::size_t budget = 100;         ///< evaluations (rounded up to whole batches)
  std::size_t batch = 8;            ///< designs per batch (the optimizer's population)
  std::uint64_t seed = 0;
  AdversarialConfig adversarial;  ///< adversarial.falsify empty: plain tuning
  bool is_adversarial() const { return !adversarial.falsify.empty(); }
  /// Several objectives (nsga2): a Pareto front instead of a single best design.
  bool pareto() const { return optimizer == "nsga2"; }
};

namespace loader {
class StudyFile;

/// Reads and validates every [[tune]] of `file` against the loaded study `ps` (its sweeps and
/// their base runs). Throws ConfigError at file:line:col with the key, value and rule.
std::vector<TuneConfig> read_tunes(const StudyFile& file, const PreparedStudy& ps);
}  // namespace loader

}  // namespace vsclab
