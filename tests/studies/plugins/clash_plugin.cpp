// A plug-in whose controller name clashes with the built-in "vsc2".
#include "vsclab/controllers/suboptimal_2vsc.h"
#include "vsclab/core/plugin.h"

namespace {
void register_clash(vsclab::Catalog& c) {
  vsclab::add_component<vsclab::Suboptimal2Vsc>(c.controllers, "clashing name");
}
}  // namespace

VSCLAB_PLUGIN(register_clash)
