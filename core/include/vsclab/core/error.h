#pragma once
/// \file error.h
/// Error types. Policy (after Drake): caller mistakes throw and are unit-tested;
/// framework invariants are asserts.
///  - ConfigError / ParamError: bad input (parameter, study file, name). The CLI exits with 2.
/// A run that fails numerically (a non-finite or exploding state) is not an exception: the
/// simulator returns RunResult{ok = false, reason} so a study can go on with its other runs.

#include <stdexcept>
#include <string>

namespace vsclab {

/// Bad input from the caller: a parameter out of range, an unknown name, a malformed file.
class ConfigError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A parameter that violates its rule. Carries the pieces so callers (the study loader)
/// can prefix the file and line: "mass_spring_damper: mass_kg = -1 must be > 0 (kg)".
class ParamError : public ConfigError {
 public:
  ParamError(std::string component, std::string key, std::string value, std::string rule);
  const std::string& component() const { return component_; }
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string component_, key_, value_, rule_;
};

}  // namespace vsclab
