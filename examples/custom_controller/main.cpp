// The whole vsclab command line (run/sweep, list, describe, --set, -j, --plugin, --fresh, the
// exit codes) with this project's component linked in beside the built-in ones:
//   run_twisting run twisting.toml --out out --no-plots
//   run_twisting describe twisting
//   run_twisting list controllers

#include "vsclab/studies/cli.h"

namespace example {
void register_twisting(vsclab::Catalog& catalog);
}

int main(int argc, char** argv) {
  return vsclab::cli_main(argc, argv, {example::register_twisting});
}
