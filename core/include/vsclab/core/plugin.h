#pragma once
/// \file plugin.h
/// Run-time plug-ins: a shared library that adds components to a Catalog through one C entry
/// point. A plug-in source declares its registration function with VSCLAB_PLUGIN:
///
/// \code
///   #include "vsclab/core/plugin.h"
///   void register_mine(vsclab::Catalog& c) {
///     vsclab::add_component<Twisting>(c.controllers, "twisting", "twisting algorithm");
///   }
///   VSCLAB_PLUGIN(register_mine)
/// \endcode
///
/// which defines
///   extern "C" int  vsclab_plugin_api_version(void);          // returns VSCLAB_PLUGIN_API_VERSION
///   extern "C" void vsclab_plugin_register(vsclab::Catalog*);  // calls register_mine
///
/// The host (`vsclab run --plugin FILE`, or load_plugin()) checks the version before it calls
/// the registration, and refuses a file that is not a library, a library without the entry
/// points, another API version, and a component name that is already taken, naming the file.
/// The version changes whenever the Catalog, the component interfaces or the parameter types
/// change layout; a plug-in must be built with the same compiler family and standard library as
/// the host, since C++ objects cross the boundary.

#include <filesystem>
#include <string>

#include "vsclab/core/catalog.h"

#define VSCLAB_PLUGIN_API_VERSION 5

#define VSCLAB_PLUGIN(register_function)                                                  \
  extern "C" __attribute__((visibility("default"))) int vsclab_plugin_api_version(void) { \
    return VSCLAB_PLUGIN_API_VERSION;                                                     \
  }                                                                                       \
  extern "C" __attribute__((visibility("default"))) void vsclab_plugin_register(          \
      vsclab::Catalog* c) {                                                               \
    register_function(*c);                                                                \
  }

namespace vsclab {

/// Loads the plug-in at `path` and adds its components to `catalog`, marked with the file as
/// their origin. Throws ConfigError naming the file and the problem. The library stays loaded
/// for the life of the process (its components may be in use).
void load_plugin(const std::filesystem::path& path, Catalog& catalog);

}  // namespace vsclab
