#pragma once
/// \file test_constants.h
/// Constants several test files use, defined once: the unity build (VSCLAB_UNITY_BUILD) compiles
/// a test executable's files in batches, one unit each, where two definitions would clash.

#include <filesystem>
#include <limits>
#include <numbers>

namespace vsclab_test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kPi = std::numbers::pi;
/// The studies' test data (tests/studies/data).
inline const std::filesystem::path kData =
    std::filesystem::path(VSCLAB_SOURCE_DIR) / "tests/studies/data";

}  // namespace vsclab_test
