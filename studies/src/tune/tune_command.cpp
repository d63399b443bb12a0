#include "tune/tune_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/search_command.h"
#include "vsclab/studies/tuning.h"

namespace vsclab {

int tune_command(const RunArgs& a, const Catalog& catalog, const TransportFactory& transport,
                 int* argc, char*** argv) {
  SearchSetup s = prepare_search(a, "tuning", transport, argc, argv);
  const TuningOutcome o =
      run_search(s, [&] { return tune_study(s.study, catalog, a.sets, s.out, s.options); });
  if (o.interrupted) return report_search_interrupted(s, "the tuning");
  bool all = true;
  for (const auto& t : o.tunes) {
    all = all && t.feasible;
    if (!a.quiet && s.rank0())
      fmt::print(
          "tune {}: {} evaluations, best objective {:.6g}{} (validation {:.6g}) at {} = "
          "{}; {}\n",
          t.name, t.evaluations, t.objective, t.feasible ? "" : " INFEASIBLE",
          t.validation_objective, fmt::join(t.keys, ", "), fmt::join(t.best, ", "),
          t.tuned_file.string());
  }
  if (!a.quiet && s.rank0())
    fmt::print("elapsed {:.1f} s; report: {}\n", o.wall_time_s, (s.out / "tuning.md").string());
  return all ? 0 : 1;
}

}  // namespace vsclab
