// A plug-in that declares another plug-in API version.
#include "vsclab/core/catalog.h"

extern "C" __attribute__((visibility("default"))) int vsclab_plugin_api_version(void) {
  return 999;
}
extern "C" __attribute__((visibility("default"))) void vsclab_plugin_register(vsclab::Catalog*) {}
