#pragma once
/// \file conformance_test_support.h
/// Helpers of the conformance tests (test_conformance.cpp, test_conformance_params.cpp): the
/// catalog under test, its components enumerated at run time, their parameter specs, and
/// building any of them.

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/core/error.h"
#include "vsclab/core/plugin.h"
#include "vsclab/studies/builtin.h"

namespace vsclab {

/// The built-in catalog plus the plug-ins named in VSCLAB_PLUGINS (paths separated by ':'), so a
/// plug-in author can run this conformance suite on their own components:
///   VSCLAB_PLUGINS=./libtwisting.so build/tests/core/test_conformance
inline const Catalog& catalog() {
  static const Catalog c = [] {
    Catalog cat = make_builtin_catalog();
    if (const char* env = std::getenv("VSCLAB_PLUGINS")) {
      std::string list(env);
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t end = list.find(':', start);
        const std::string path =
            list.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!path.empty()) {
          try {
            load_plugin(path, cat);
          } catch (const ConfigError& e) {
            std::fprintf(stderr, "VSCLAB_PLUGINS: %s\n", e.what());
            std::exit(2);
          }
        }
        if (end == std::string::npos) break;
        start = end + 1;
      }
    }
    return cat;
  }();
  return c;
}

struct Component {
  std::string kind;  ///< registry kind: "plants", "actuators", "filters", "controllers"
  std::string name;
};

inline std::ostream& operator<<(std::ostream& os, const Component& c) {
  return os << c.kind << "/" << c.name;
}

template <class I>
inline void collect(const Registry<I>& r, std::vector<Component>& out) {
  for (const auto& kv : r.entries()) out.push_back({r.kind(), kv.first});
}

inline std::vector<Component> block_components() {
  const Catalog& c = catalog();
  std::vector<Component> out;
  collect(c.plants, out);
  collect(c.actuators, out);
  collect(c.filters, out);
  return out;
}

inline std::vector<Component> controller_components() {
  std::vector<Component> out;
  collect(catalog().controllers, out);
  return out;
}

/// Sources and surfaces built from their parameters (not a composite such as `sum`).
template <class I>
inline void collect_parametric(const Registry<I>& r, std::vector<Component>& out) {
  for (const auto& kv : r.entries())
    if (!kv.second.composite) out.push_back({r.kind(), kv.first});
}

inline std::vector<Component> source_components() {
  std::vector<Component> out;
  collect_parametric(catalog().sources, out);
  return out;
}

inline std::vector<Component> surface_components() {
  std::vector<Component> out;
  collect_parametric(catalog().surfaces, out);
  return out;
}

inline std::vector<Component> all_components() {
  auto out = block_components();
  for (const auto& more : {controller_components(), source_components(), surface_components()})
    out.insert(out.end(), more.begin(), more.end());
  return out;
}

inline std::string sanitize(const std::string& s) {
  std::string out;
  for (char ch : s) out += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return out;
}

/// f(registry) with the typed registry of `c`'s kind.
template <class F>
decltype(auto) with_registry(const Component& c, F&& f) {
  const Catalog& cat = catalog();
  if (c.kind == "plants") return f(cat.plants);
  if (c.kind == "actuators") return f(cat.actuators);
  if (c.kind == "filters") return f(cat.filters);
  if (c.kind == "sources") return f(cat.sources);
  if (c.kind == "surfaces") return f(cat.surfaces);
  return f(cat.controllers);
}

inline const std::vector<ParamSpec>& specs_of(const Component& c) {
  return with_registry(
      c, [&](const auto& r) -> const std::vector<ParamSpec>& { return r.at(c.name).params; });
}

inline std::unique_ptr<const ContinuousBlock> make_block(const Component& c,
                                                         const ParamMap& m = {}) {
  const Catalog& cat = catalog();
  if (c.kind == "plants") return cat.plants.create(c.name, m);
  if (c.kind == "actuators") return cat.actuators.create(c.name, m);
  if (c.kind == "filters") return cat.filters.create(c.name, m);
  throw std::logic_error("not a block kind: " + c.kind);
}

/// Builds any component (the result is discarded).
inline void make_any(const Component& c, const ParamMap& m) {
  with_registry(c, [&](const auto& r) { r.create(c.name, m); });
}

}  // namespace vsclab
