#include "vsclab/studies/builtin.h"

#include "vsclab/controllers/register.h"
#include "vsclab/plants/register.h"

namespace vsclab {

Catalog make_builtin_catalog() {
  Catalog c;
  register_core(c);
  register_plants(c);
  register_controllers(c);
  return c;
}

const Catalog& builtin_catalog() {
  static const Catalog catalog = make_builtin_catalog();
  return catalog;
}

}  // namespace vsclab
