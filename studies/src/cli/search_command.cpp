#include "cli/search_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "cli/stop_signals.h"
#include "vsclab/studies/progress.h"

namespace vsclab {

SearchSetup prepare_search(const RunArgs& a, std::string_view command,
                           std::string_view out_suffix) {
  // Every process of an MPI job would run the whole search into the same folder: refuse it.
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
      throw std::runtime_error(
          fmt::format("`vsclab {}` runs in one process (its threads share each batch): run it "
                      "without mpirun",
                      command));
  SearchSetup s;
  s.options.plots = !a.no_plots;
  s.options.quiet = true;
  s.options.progress = !a.quiet && stderr_is_terminal();
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  s.options.threads = a.threads > 0 ? a.threads : hw;
  s.options.fresh = a.fresh;
  s.options.cancel = install_stop_signals();
  s.study = a.study_file;
  s.out = a.out_dir.empty() ? std::filesystem::path("results") /
                                  fmt::format("{}_{}", s.study.stem().string(), out_suffix)
                            : std::filesystem::path(a.out_dir);
  return s;
}

int report_search_interrupted(const std::filesystem::path& out, std::string_view what) {
  fmt::print(stderr,
             "vsclab: interrupted: run the same command again to resume {} from the journals "
             "in {}\n",
             what, out.string());
  return 130;
}

}  // namespace vsclab
