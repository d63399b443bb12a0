#include "vsclab/core/error.h"

#include <fmt/format.h>

namespace vsclab {

ParamError::ParamError(std::string component, std::string key, std::string value, std::string rule)
    : ConfigError(fmt::format("{}: {} = {} {}", component, key, value, rule)),
      component_(std::move(component)),
      key_(std::move(key)),
      value_(std::move(value)),
      rule_(std::move(rule)) {}

}  // namespace vsclab
