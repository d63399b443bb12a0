#include "vsclab/core/surface.h"

#include "vsclab/core/error.h"

namespace vsclab {

Surface::Surface(std::string type_name, int num_outputs)
    : type_name_(std::move(type_name)), num_outputs_(num_outputs) {
  if (num_outputs < 1) throw ConfigError(type_name_ + ": a surface gives at least one value");
}

Surface::~Surface() = default;

}  // namespace vsclab
