#pragma once
/// \file key_location.h
/// Where a key of a configured component was set, and a component's own check (a ParamError)
/// reported there as a ConfigError.

#include <string>
#include <string_view>

#include "vsclab/core/error.h"
#include "vsclab/studies/study_config.h"

namespace vsclab::loader {

/// The location of `key` in `c`: where it was set; for an expression of keys such as
/// "t_end_s - t0_s", where the first of its keys that was set was; else the table's location.
std::string key_location(const ComponentConfig& c, std::string_view key);

/// Throws `e` as "<key location>: <context>: <key> = <value> <rule>".
[[noreturn]] void throw_at_key(const ParamError& e, const ComponentConfig& c,
                               const std::string& context);

}  // namespace vsclab::loader
