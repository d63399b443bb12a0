# Precompiled headers for the project's own heavy targets (not installed: a build-time measure).
#
#   vsclab_precompile_headers(<target> [EIGEN] [GTEST] [TOML])
#       gives <target> one precompiled header of the standard library headers and fmt that most
#       of its units include; EIGEN adds <Eigen/Core>, GTEST GoogleTest and TOML toml++.
#
# A longer list (twice the standard headers, and the core loop headers) compiled the Release
# build in the same time (555 s against 554 s summed over units), so the short one stays.
#
# Parsing those headers was most of the compile time of a unit (`g++ -fsyntax-only` of
# <Eigen/Core> 1.2 s, <gtest/gtest.h> 1.2 s, <toml++/toml.h> 1.2 s, C++20's <functional> +
# <variant> + <map> + <string> 0.5 s, against 2-3 s for a whole small unit at -O3;
# docs/development.md has the figures). A target gets its own precompiled header (Clang refuses
# one made with other definitions), so only targets with many units use one. The per-ISA lane
# units are compiled with other target options and skip it (vsclab_lane_components(), vsclab_lane_units()).
#
# VSCLAB_PCH=OFF builds without them. No CI stage does: a unit that needs a standard header it
# does not include compiles there; the installed headers are compiled without precompiled
# headers by the SDK check's example.
option(VSCLAB_PCH "Use precompiled headers for the project's heavy targets" ON)

set(VSCLAB_PCH_STD <algorithm> <array> <cmath> <cstddef> <cstdint> <functional> <limits> <map>
    <memory> <optional> <span> <stdexcept> <string> <string_view> <utility> <variant> <vector>
    <fmt/format.h>)

function(vsclab_precompile_headers target)
  if(NOT VSCLAB_PCH)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 arg "EIGEN;GTEST;TOML" "" "")
  set(headers ${VSCLAB_PCH_STD})
  if(arg_EIGEN)
    list(APPEND headers <Eigen/Core>)
  endif()
  if(arg_GTEST)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  if(arg_TOML)
    list(APPEND headers <toml++/toml.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
  # Through a precompiled header, GCC 12 reports libstdc++'s own -Wstringop-overflow false
  # positives (std::string's operator+ inlined), which it keeps quiet in a system header; the
  # code is the same (objdump -d of sweep_table.cpp's object with and without the header).
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-stringop-overflow>)
endfunction()
