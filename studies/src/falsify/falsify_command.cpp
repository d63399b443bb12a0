#include "falsify/falsify_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/search_command.h"
#include "vsclab/studies/falsify.h"

namespace vsclab {

int falsify_command(const RunArgs& a, const Catalog& catalog, const TransportFactory& transport,
                    int* argc, char*** argv) {
  SearchSetup s = prepare_search(a, "falsify", transport, argc, argv);
  const FalsifyOutcome o =
      run_search(s, [&] { return falsify_study(s.study, catalog, a.sets, s.out, s.options); });
  if (o.interrupted) return report_search_interrupted(s, "the search");
  for (const auto& f : o.falsifies) {
    if (a.quiet || !s.rank0()) continue;
    std::string searches;
    for (std::size_t k = 0; k < f.searches.size(); ++k)
      searches += fmt::format("{}{} {:.6g} ({} scenarios)", k ? ", " : "", f.searches[k],
                              f.worst[k], f.evaluations[k]);
    fmt::print("falsify {}: worst {}; at {} = {}; {}\n", f.name, searches, fmt::join(f.keys, ", "),
               fmt::join(f.worst_values, ", "), f.worst_file.string());
  }
  if (!a.quiet && s.rank0())
    fmt::print("elapsed {:.1f} s; report: {}\n", o.wall_time_s, (s.out / "falsify.md").string());
  return 0;
}

}  // namespace vsclab
