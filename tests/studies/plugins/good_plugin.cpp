// A minimal valid plug-in for the tests: a constant-command controller named "test_constant".
#include "vsclab/controllers/passive.h"
#include "vsclab/core/plugin.h"

namespace {
void register_test(vsclab::Catalog& c) {
  // The built-in Passive class under another name.
  typename vsclab::Registry<vsclab::Controller>::Entry e;
  e.name = "test_constant";
  e.description = "constant command (test plug-in)";
  e.params = vsclab::PassiveParams::schema().specs();
  e.factory = [](const vsclab::ParamMap& m) -> std::unique_ptr<const vsclab::Controller> {
    return std::make_unique<vsclab::Passive>(vsclab::PassiveParams::schema().from_map(m));
  };
  c.controllers.add(std::move(e));
}
}  // namespace

VSCLAB_PLUGIN(register_test)
