// Runs a study that uses the twisting controller, with the framework's own machinery: the
// built-in catalog plus this project's component, linked in (no plug-in loading).
//   run_twisting twisting.toml [OUT_DIR]

#include <cstdio>

#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/runner.h"
#include "vsclab/studies/study.h"

namespace example {
void register_twisting(vsclab::Catalog& catalog);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s STUDY.toml [OUT_DIR]\n", argv[0]);
    return 2;
  }
  try {
    vsclab::Catalog catalog = vsclab::make_builtin_catalog();
    example::register_twisting(catalog);
    const vsclab::PreparedStudy study = vsclab::load_study(argv[1], catalog);
    const vsclab::StudyOutcome outcome = vsclab::run_study(study, argc > 2 ? argv[2] : "results/twisting", {.plots = false, .quiet = false});
    return outcome.all_ok() ? 0 : 1;
  } catch (const vsclab::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
