#include "cli/search_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "cli/stop_signals.h"
#include "vsclab/studies/progress.h"

namespace vsclab {

SearchSetup prepare_search(const RunArgs& a, std::string_view out_suffix,
                           const TransportFactory& make_transport, int* argc, char*** argv) {
  SearchSetup s;
  if (make_transport) s.transport = make_transport(argc, argv);
  const int per_node = s.transport ? s.transport->local_size() : 1;
  s.options.transport = s.transport.get();
  s.options.plots = !a.no_plots;
  s.options.quiet = true;
  s.options.progress = !a.quiet && stderr_is_terminal() && s.rank0();
  const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  s.options.threads = a.threads > 0 ? a.threads : std::max(1, hw / per_node);
  s.options.fresh = a.fresh;
  s.options.cancel = install_stop_signals();
  s.study = a.study_file;
  s.out = a.out_dir.empty() ? std::filesystem::path("results") /
                                  fmt::format("{}_{}", s.study.stem().string(), out_suffix)
                            : std::filesystem::path(a.out_dir);
  return s;
}

void fail_search_job(SearchSetup& s, const std::exception& e) {
  if (!s.transport || s.transport->size() == 1) return;
  fmt::print(stderr, "vsclab: error: {}\n", e.what());
  s.transport->abort_job(1);
}

int report_search_interrupted(const SearchSetup& s, std::string_view what) {
  if (s.rank0())
    fmt::print(stderr,
               "vsclab: interrupted: run the same command again to resume {} from the journals "
               "in {}\n",
               what, s.out.string());
  return 130;
}

}  // namespace vsclab
