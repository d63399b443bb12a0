#!/usr/bin/env bash
# The study tests' scratch folders (cli_support.h, ScratchFolders) are removed when the test
# process ends with every test passed, and kept with VSCLAB_KEEP_SCRATCH. Both runs use a
# temporary folder of their own as TMPDIR, where the folders are made.
#   scratch_cleanup.sh TEST_BINARY GTEST_FILTER WORKDIR
set -euo pipefail
binary=$1 filter=$2 work=$3
rm -rf "$work"
mkdir -p "$work/kept" "$work/removed"
TMPDIR="$work/kept" VSCLAB_KEEP_SCRATCH=1 "$binary" --gtest_filter="$filter" > "$work/kept.log"
kept=$(find "$work/kept" -mindepth 1 -maxdepth 1 -name 'vsclab_*' | wc -l)
if [ "$kept" -eq 0 ]; then
  echo "FAIL: with VSCLAB_KEEP_SCRATCH the tests $filter left no scratch folder in $work/kept" >&2
  exit 1
fi
TMPDIR="$work/removed" "$binary" --gtest_filter="$filter" > "$work/removed.log"
left=$(find "$work/removed" -mindepth 1 -maxdepth 1 | wc -l)
if [ "$left" -ne 0 ]; then
  echo "FAIL: the passing tests $filter left $left entries in $work/removed:" >&2
  ls "$work/removed" >&2
  exit 1
fi
echo "kept with VSCLAB_KEEP_SCRATCH: $kept scratch folders; without it: none left"
rm -rf "$work"
