#include "falsify/falsify_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/search_command.h"
#include "vsclab/studies/falsify.h"

namespace vsclab {

int falsify_command(const RunArgs& a, const Catalog& catalog) {
  const SearchSetup s = prepare_search(a, "falsify", "falsify");
  const FalsifyOutcome o = falsify_study(s.study, catalog, a.sets, s.out, s.options);
  if (o.interrupted) return report_search_interrupted(s.out, "the search");
  for (const auto& f : o.falsifies) {
    if (a.quiet) continue;
    std::string searches;
    for (std::size_t s = 0; s < f.searches.size(); ++s)
      searches += fmt::format("{}{} {:.6g} ({} scenarios)", s ? ", " : "", f.searches[s],
                              f.worst[s], f.evaluations[s]);
    fmt::print("falsify {}: worst {}; at {} = {}; {}\n", f.name, searches, fmt::join(f.keys, ", "),
               fmt::join(f.worst_values, ", "), f.worst_file.string());
  }
  if (!a.quiet)
    fmt::print("elapsed {:.1f} s; report: {}\n", o.wall_time_s, (s.out / "falsify.md").string());
  return 0;
}

}  // namespace vsclab
