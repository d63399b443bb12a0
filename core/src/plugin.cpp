#include "vsclab/core/plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <fstream>

#include "vsclab/core/error.h"

namespace vsclab {

void load_plugin(const std::filesystem::path& path, Catalog& catalog) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(fmt::format("plug-in {}: no such file", file));
  {
    char magic[4] = {};
    std::ifstream in(path, std::ios::binary);
    in.read(magic, 4);
    if (in.gcount() != 4 || magic[0] != 0x7f || magic[1] != 'E' || magic[2] != 'L' ||
        magic[3] != 'F')
      throw ConfigError(fmt::format("plug-in {}: not a shared library (no ELF header)", file));
  }
  // A relative path without a slash would make dlopen search the library path instead.
  const std::string open_path = path.has_parent_path() ? file : "./" + file;
  void* handle = ::dlopen(open_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw ConfigError(fmt::format("plug-in {}: cannot be loaded: {}", file, ::dlerror()));
  using VersionFn = int (*)();
  using RegisterFn = void (*)(Catalog*);
  auto version = reinterpret_cast<VersionFn>(::dlsym(handle, "vsclab_plugin_api_version"));
  auto reg = reinterpret_cast<RegisterFn>(::dlsym(handle, "vsclab_plugin_register"));
  if (!version || !reg) {
    ::dlclose(handle);
    throw ConfigError(
        fmt::format("plug-in {}: not a vsclab plug-in: the entry point {} is missing (declare the "
                    "registration with "
                    "VSCLAB_PLUGIN(...) from vsclab/core/plugin.h)",
                    file, version ? "vsclab_plugin_register" : "vsclab_plugin_api_version"));
  }
  const int v = version();
  if (v != VSCLAB_PLUGIN_API_VERSION) {
    ::dlclose(handle);
    throw ConfigError(fmt::format(
        "plug-in {}: built for plug-in API version {}, this vsclab has version {}; rebuild it "
        "against this vsclab",
        file, v, VSCLAB_PLUGIN_API_VERSION));
  }
  // Register into a scratch catalog first, so a clash leaves `catalog` untouched.
  Catalog added;
  added.set_origin(file);
  try {
    reg(&added);
  } catch (const std::exception& e) {
    throw ConfigError(fmt::format("plug-in {}: its registration failed: {}", file, e.what()));
  }
  auto check = [&](const auto& from, const auto& into) {
    for (const auto& [name, e] : from.entries())
      if (into.contains(name))
        throw ConfigError(fmt::format(
            "plug-in {}: {} \"{}\" clashes with an existing component of that name (from {})", file,
            from.kind().substr(0, from.kind().size() - 1), name, into.at(name).origin));
  };
  check(added.plants, catalog.plants);
  check(added.actuators, catalog.actuators);
  check(added.filters, catalog.filters);
  check(added.controllers, catalog.controllers);
  auto move = [](auto& from, auto& into) {
    for (const auto& [name, e] : from.entries()) into.add(e);
  };
  move(added.plants, catalog.plants);
  move(added.actuators, catalog.actuators);
  move(added.filters, catalog.filters);
  move(added.controllers, catalog.controllers);
  // The handle is deliberately never closed: the catalog now holds the plug-in's factories.
}

}  // namespace vsclab
