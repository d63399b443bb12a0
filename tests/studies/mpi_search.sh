#!/usr/bin/env bash
# `vsclab tune` or `vsclab falsify` run by one process with two threads and by `mpirun -np 2`
# (one thread each) must give byte-identical result folders: every file but the journals, which
# differ in any two runs (each record holds its run's wall time, and under MPI each rank keeps
# its own journal, journal/runs-<rank>.jsonl), and but the number in tuning.md's "wall time of
# this invocation X s" (masked, as tests/tools/regenerate_reports.sh does). Then the same
# command under mpirun resumes the threaded run's folder without simulating anything.
#   mpi_search.sh tune|falsify VSCLAB MPIEXEC STUDY WORKDIR
set -euo pipefail
cmd=$1 vsclab=$2 mpiexec=$3 study=$4 work=$5
rm -rf "$work"
mkdir -p "$work"
# Open MPI refuses to start as root unless told; CI runs as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One machine: no network transports needed, and allow more ranks than cores.
export OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
# Both into the same folder, moved aside after each: files that name their folder (falsify's
# worst/ run) are then the same.
"$vsclab" "$cmd" "$study" --out "$work/out" --no-plots --quiet -j 2
mv "$work/out" "$work/threads"
"$mpiexec" --oversubscribe -np 2 "$vsclab" "$cmd" "$study" --out "$work/out" --no-plots --quiet
mv "$work/out" "$work/mpi"
# Resuming across MPI: `mpirun -np 2` into a copy of the threaded run's folder takes every run
# from that run's journals (both ranks read them alike) and simulates none: no journal is
# written to.
cp -r "$work/threads" "$work/out"
touch "$work/before-resume"
"$mpiexec" --oversubscribe -np 2 "$vsclab" "$cmd" "$study" --out "$work/out" --no-plots --quiet
mv "$work/out" "$work/resumed"
status=0
mask() { sed -E 's/wall time of this invocation [0-9.]+ s/wall time of this invocation (masked) s/' "$1"; }
if diff -r -x journal -x tuning.md "$work/threads" "$work/mpi"; then
  echo "same: every file but the journals and tuning.md"
else
  echo "FAIL: $cmd: the folders differ" >&2
  status=1
fi
if [ -f "$work/threads/tuning.md" ] || [ -f "$work/mpi/tuning.md" ]; then
  if diff <(mask "$work/threads/tuning.md") <(mask "$work/mpi/tuning.md"); then
    echo "same: tuning.md (wall times masked)"
  else
    echo "FAIL: tuning.md differs (wall times masked)" >&2
    status=1
  fi
fi
# The result files are there, and both ranks ran cases: each batch's journal folder holds one
# file per rank.
report=$([ "$cmd" = tune ] && echo tuning.md || echo falsify.md)
[ -f "$work/mpi/$report" ] || { echo "FAIL: no $report" >&2; status=1; }
n0=$(find "$work/mpi" -path '*/batches/*/journal/runs-0.jsonl' | wc -l)
n1=$(find "$work/mpi" -path '*/batches/*/journal/runs-1.jsonl' | wc -l)
echo "$n0 batch journal(s) of rank 0, $n1 of rank 1"
[ "$n0" -gt 0 ] && [ "$n0" -eq "$n1" ] || { echo "FAIL: rank 1 did not share every batch" >&2; status=1; }
if diff -r -x journal -x tuning.md "$work/threads" "$work/resumed" &&
  { [ ! -f "$work/threads/tuning.md" ] ||
    diff <(mask "$work/threads/tuning.md") <(mask "$work/resumed/tuning.md"); }; then
  echo "same: the run resumed under mpirun from the threaded run's journals"
else
  echo "FAIL: the run resumed under mpirun differs" >&2
  status=1
fi
# (falsify reruns its worst scenario, worst/, as a study of its own: not from the journals.)
fresh=$(find "$work/resumed" -path '*/journal/*.jsonl' -not -path '*/worst/*' \
  -newer "$work/before-resume" -size +0 | wc -l)
[ "$fresh" -eq 0 ] || { echo "FAIL: the resumed run simulated again ($fresh journal(s) grew)" >&2; status=1; }
[ $status -eq 0 ] && rm -rf "$work"
exit $status
