#pragma once
/// \file numbered_names.h
/// (internal) Default names of states and memory: prefix0, prefix1, ...

#include <string>
#include <vector>

namespace vsclab::detail {

inline std::vector<std::string> numbered_names(const char* prefix, int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back(prefix + std::to_string(i));
  return out;
}

}  // namespace vsclab::detail
