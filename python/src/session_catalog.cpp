#include "session_catalog.h"

#include <map>
#include <mutex>

#include "vsclab/studies/builtin.h"

namespace vsclab::python {
namespace {

struct Session {
  std::mutex mutex;                                                // guards what follows
  std::map<std::string, Registry<Controller>::Entry> controllers;  // the ones added here
  std::shared_ptr<const Catalog> catalog;                          // null: the built-ins only
};

Session& session() {
  static Session s;
  return s;
}

/// The built-ins and `added` (Registry::add refuses a built-in name).
std::shared_ptr<const Catalog> catalog_with(
    const std::map<std::string, Registry<Controller>::Entry>& added) {
  if (added.empty()) return nullptr;
  auto c = std::make_shared<Catalog>(builtin_catalog());
  for (const auto& kv : added) c->controllers.add(kv.second);
  return c;
}

}  // namespace

std::shared_ptr<const Catalog> session_catalog() {
  Session& s = session();
  const std::lock_guard<std::mutex> lock(s.mutex);
  if (s.catalog) return s.catalog;
  return {std::shared_ptr<const Catalog>(), &builtin_catalog()};  // aliasing: owns nothing
}

void add_session_controller(Registry<Controller>::Entry entry, bool replace) {
  Session& s = session();
  const std::lock_guard<std::mutex> lock(s.mutex);
  auto added = s.controllers;
  if (replace) added.erase(entry.name);
  const std::string name = entry.name;
  if (const auto it = added.find(name); it != added.end())
    throw_duplicate_component("controllers", name, it->second.origin, entry.origin);
  added.emplace(name, std::move(entry));
  s.catalog = catalog_with(added);  // throws (a built-in name) before anything changes
  s.controllers = std::move(added);
}

bool remove_session_controller(const std::string& name) {
  Session& s = session();
  const std::lock_guard<std::mutex> lock(s.mutex);
  auto added = s.controllers;
  if (!added.erase(name)) return false;
  s.catalog = catalog_with(added);
  s.controllers = std::move(added);
  return true;
}

}  // namespace vsclab::python
