// Adversarial (min–max) tuning (tune_config.h AdversarialConfig; issue #22 item 3): rounds of
// design search and falsification. Round k tunes on the training set T_k from the base run's
// design (every round's table then reads like a plain tuning's: its first row is the start on
// that round's set), and falsifies its design d_k over the box of a
// [[falsify]] section; if the falsifier finds a scenario with robustness ρ < 0, the worst one
// found joins the set, T_{k+1} = T_k ∪ {w_k}. It stops at the first round with no violation
// within the falsifier's budget, or after the cap on rounds: the design is the last round's.
// This is the scenario-based (outer-approximation) scheme for min_d max_w J(d, w): each added
// worst case cuts away the designs it defeats.
#include <fmt/format.h>

#include <memory>

#include "falsify/falsify_problem.h"
#include "falsify/falsify_run.h"
#include "tune/tuning_run.h"

namespace vsclab {

void run_adversarial(TuningProblem& p, const FalsifyStudy& fs, const Catalog& catalog,
                     const std::filesystem::path& dir, const RunOptions& opt,
                     TuningProgress& progress, TuneRun& run) {
  const TuneConfig& tc = p.tune();
  const AdversarialConfig& ad = tc.adversarial;
  const FalsifyConfig& box_config = fs.falsifies.at(ad.falsify_index);
  // The box without a design: the added scenarios' keys, under each design of later rounds.
  const auto box = std::make_shared<const FalsifyProblem>(fs, box_config, catalog);
  for (const FalsifyKey& k : box_config.keys) run.box_keys.push_back(k.param.key);
  std::vector<std::size_t> training = tc.training_runs;
  for (std::size_t round = 1; round <= ad.rounds; ++round) {
    const std::filesystem::path round_dir = dir / fmt::format("round{}", round);
    AdversarialRound r;
    for (std::size_t s : training) {
      r.training_names.push_back(p.scenario_name(s));
      r.training_values.push_back(p.scenario_values(s, run.box_keys));
    }
    search_designs(p, training, p.start(), round_dir, opt, progress, r.rows);
    progress.done += r.rows.size();
    r.best = best_row(r.rows);
    const std::vector<double> design = r.rows[r.best].values;
    // The falsification of the round's design: the section's own search, without its baseline,
    // on `budget` scenarios, with a seed of its own per round.
    FalsifyConfig fc = box_config;
    fc.budget = ad.budget;
    fc.baseline = false;
    fc.seed = box_config.seed + round - 1;
    const FalsifyProblem attack(fs, fc, catalog,
                                [&](loader::CaseLayer& l) { set_design(l, tc, design); });
    RunOptions quiet = opt;
    quiet.progress = false;  // the tuning's progress line stays the only one
    const FalsifyRun fr = run_falsify(attack, round_dir / "falsify", quiet);
    if (fr.interrupted) throw SearchInterrupted{};
    const FalsifySearch& s = fr.searches.front();
    const FalsifyRow& worst = s.rows[s.worst];
    r.worst = worst.values;
    r.robustness = -worst.badness;
    r.falsified = s.rows.size();
    const bool last = !r.violation() || round == ad.rounds;
    run.rounds.push_back(std::move(r));
    if (last) break;
    training.push_back(p.add_scenario(box, worst.values));  // box: shared with `p`
  }
  run.rows = run.rounds.back().rows;
  run.best = run.rounds.back().best;
}

}  // namespace vsclab
