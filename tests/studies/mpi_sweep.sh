#!/usr/bin/env bash
# The same sweep run by one process with two threads and by `mpirun -np 2` (one thread each)
# must give byte-identical result files.
#   mpi_sweep.sh VSCLAB MPIEXEC STUDY WORKDIR
set -euo pipefail
vsclab=$1 mpiexec=$2 study=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
# Open MPI refuses to start as root unless told; CI runs as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One machine: no network transports needed, and allow more ranks than cores.
export OMPI_MCA_btl=self,vader OMPI_MCA_rmaps_base_oversubscribe=1
"$vsclab" sweep "$study" --out "$work/threads" --no-plots --quiet -j 2
"$mpiexec" --oversubscribe -np 2 "$vsclab" sweep "$study" --out "$work/mpi" --no-plots --quiet
test -f "$work/mpi/journal/runs-0.jsonl" && test -f "$work/mpi/journal/runs-1.jsonl" || {
  echo "FAIL: expected one journal per rank in $work/mpi/journal" >&2; exit 1; }
status=0
for f in sweep_robust.csv sweep_robust.json summary.json report.md vsc2.csv vsc2.json smc1.csv smc1.json figures/map.dat; do
  if cmp -s "$work/threads/$f" "$work/mpi/$f"; then echo "same: $f"; else echo "FAIL: $f differs" >&2; status=1; fi
done
rows=$(($(wc -l < "$work/mpi/sweep_robust.csv") - 1))
[ "$rows" -eq 30 ] || { echo "FAIL: $rows cases in the table, expected 30" >&2; status=1; }
# Both ranks ran cases: each journal holds about half of the 32 runs.
for r in 0 1; do
  n=$(wc -l < "$work/mpi/journal/runs-$r.jsonl")
  echo "rank $r ran $n run(s)"
  [ "$n" -eq 16 ] || { echo "FAIL: rank $r ran $n runs, expected 16" >&2; status=1; }
done
[ $status -eq 0 ] && rm -rf "$work"
exit $status
