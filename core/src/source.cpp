#include "vsclab/core/source.h"

#include "vsclab/core/error.h"

namespace vsclab {

Source::Source(std::string type_name, int derivative_order)
    : type_name_(std::move(type_name)), derivative_order_(derivative_order) {
  if (derivative_order < 0 || derivative_order > 2)
    throw ConfigError(type_name_ + ": a source gives 0, 1 or 2 derivatives");
}

Source::~Source() = default;

}  // namespace vsclab
