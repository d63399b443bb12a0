#!/usr/bin/env bash
# check_lane_isa.sh BINARY
#
# The lane units are compiled with -mavx2 or -mavx512f (cmake/VsclabComponents.cmake). An inline
# function that such a unit emits (a std container's member, say) is a COMDAT copy, and the linker
# keeps one copy for all the callers of that function: baseline code, or the other instruction
# set's engine, would then run AVX or AVX-512 instructions on a CPU that may not have them.
#
# This lists the functions of BINARY that contain VEX or EVEX instructions (mnemonics that begin
# with v) and fails, naming them, when one does not say in its name which instruction set it is
# for: an xsimd avx2 or avx512f type, or LaneArch 1 or 2 as a template argument. Exit code 0 when
# there is none, 1 when there is one, 2 on a usage error.
set -euo pipefail
if [ $# -ne 1 ] || [ ! -f "$1" ]; then
  echo "usage: check_lane_isa.sh BINARY" >&2
  exit 2
fi
command -v objdump > /dev/null || { echo "check_lane_isa.sh: objdump not found" >&2; exit 2; }
with_avx=$(objdump -d --no-show-raw-insn -C "$1" |
  awk '/^[0-9a-f]+ <.*>:$/ { fn = $0; next }
       /:\tv[a-z0-9]+( |$)/ { if (fn != last) { print fn; last = fn } }')
total=$(printf '%s\n' "$with_avx" | grep -c . || true)
leaks=$(printf '%s\n' "$with_avx" | grep . | grep -v -E 'xsimd::(avx2|avx512f)|\(vsclab::LaneArch\)[12]' || true)
if [ "$total" -eq 0 ]; then
  # A lanes-enabled library has lane units, so an empty list means the disassembly was not read.
  echo "check_lane_isa.sh: $1: no function with AVX instructions found (is it a lanes build?)"
  exit 1
fi
if [ -n "$leaks" ]; then
  echo "check_lane_isa.sh: $1: functions with AVX instructions whose name has no instruction set:"
  printf '%s\n' "$leaks"
  exit 1
fi
echo "check_lane_isa.sh: $1: $total functions with AVX instructions, each for its own instruction set"
