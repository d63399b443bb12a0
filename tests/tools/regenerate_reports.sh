#!/usr/bin/env bash
# Regenerates the committed reports of docs/results/ into a temporary folder and compares them
# with the committed files (docs/building.md, "How each committed report is regenerated").
#
#   tests/tools/regenerate_reports.sh --vsclab PATH [--no-plots] [-j N] [--keep] [NAME...]
#
# NAME is a folder of docs/results (accuracy certified_design chattering chattering_stability
# compare compare_tuning implicit paper robust_tuning robustness textbook); none: all of them.
# Each is made by the command of command_of() below, run from the source tree with the study
# file's relative path, as the
# committed files were (summary.json's "source", the reports' "Produced by" line and tuned.toml's
# header record the path as given).
#
# What is compared: every committed file of docs/results/NAME (git ls-files; without git, every
# file of the folder) against the file of the same path in the regenerated folder, byte for
# byte. The regenerated folder holds more than was committed (each run's CSV and JSON, journals,
# figure data); those files are not compared, and their number is printed. Exceptions, each for
# a reason:
#   - robust_tuning/tuning.md and certified_design/tuning/tuning.md: each tune's line "wall time
#     of this invocation X s" is the
#     elapsed time of that search, different at every run; the number is masked on both sides
#     before the comparison, the rest of the file must be the same.
#   - *.png, the Markdown reports (*.md) and summary.json with --no-plots: gnuplot is not called,
#     so no PNG is made, and the reports and summary.json then list no figures, unlike the
#     committed ones; the scripts (.gp), the data (.dat, .csv) and the other files are compared. Without --no-plots the PNGs are compared too; they are
#     the bytes of the gnuplot that made them (Debian 12's), and another gnuplot build may draw
#     other bytes from the same script.
#   - journal/ folders: never committed (they record wall times); not compared.
#
# Exit code 0 when every compared file is the same, 1 when one differs or is missing (or a run
# failed, vsclab's exit code 1), 2 on a usage error or when vsclab exits with another code. The work folder is removed unless --keep is given.
set -euo pipefail

src=$(cd "$(dirname "$0")/../.." && pwd)
all=(accuracy certified_design chattering chattering_stability compare compare_tuning implicit
     paper robust_tuning robustness textbook)
vsclab="" plots=1 threads=() keep=0 names=()

usage() {
  sed -n '5p' "$0" >&2
  exit 2
}

while [ $# -gt 0 ]; do
  case "$1" in
    --vsclab) [ $# -ge 2 ] || usage; vsclab=$2; shift 2 ;;
    --no-plots) plots=0; shift ;;
    -j) [ $# -ge 2 ] || usage; threads=(-j "$2"); shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) usage ;;
    -*) echo "regenerate_reports.sh: unknown option $1" >&2; usage ;;
    *) names+=("$1"); shift ;;
  esac
done
[ -n "$vsclab" ] || usage
vsclab=$(cd "$(dirname "$vsclab")" && pwd)/$(basename "$vsclab")
[ -x "$vsclab" ] || { echo "regenerate_reports.sh: $vsclab is not a program" >&2; exit 2; }
[ ${#names[@]} -gt 0 ] || names=("${all[@]}")
for n in "${names[@]}"; do
  [ -d "$src/docs/results/$n" ] || { echo "regenerate_reports.sh: no docs/results/$n" >&2; exit 2; }
done

work=$(mktemp -d)
if [ $keep -eq 0 ]; then trap 'rm -rf "$work"' EXIT; else echo "work folder: $work"; fi
plot_flag=()
[ $plots -eq 1 ] || plot_flag=(--no-plots)

# The command(s) that made docs/results/$1, with the output folder $2.
command_of() {
  local name=$1 out=$2
  case "$name" in
    accuracy | compare | compare_tuning | implicit | paper | robustness | textbook)
      "$vsclab" run "studies/$name.toml" --out "$out" --quiet "${plot_flag[@]}" "${threads[@]}" ;;
    chattering | chattering_stability)
      "$vsclab" run "studies/$name.toml" --out "$out" --quiet "${plot_flag[@]}" "${threads[@]}" &&
        "$vsclab" analyze "studies/$name.toml" --out "$out/analysis" --quiet \
          "${plot_flag[@]}" "${threads[@]}" ;;
    certified_design)
      "$vsclab" run studies/certified_design.toml --out "$out" --quiet "${plot_flag[@]}" \
        "${threads[@]}" &&
        "$vsclab" falsify studies/certified_design.toml --out "$out/falsify" --quiet \
          "${plot_flag[@]}" "${threads[@]}" &&
        "$vsclab" tune studies/certified_design.toml --out "$out/tuning" --quiet \
          "${plot_flag[@]}" "${threads[@]}" ;;
    robust_tuning)
      "$vsclab" tune studies/robust_tuning.toml --out "$out" --quiet "${plot_flag[@]}" \
        "${threads[@]}" ;;
    *) echo "regenerate_reports.sh: no command for $name" >&2; return 2 ;;
  esac
}

committed_files() {  # the committed files of docs/results/$1, relative to that folder
  local dir="docs/results/$1"
  if git -C "$src" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
    git -C "$src" ls-files -- "$dir" | sed "s|^$dir/||"
  else
    (cd "$src/$dir" && find . -type f | sed 's|^\./||' | sort)
  fi
}

# Masks what legitimately differs between two runs of the same command (see the header).
masked() {
  sed -E 's/wall time of this invocation [0-9.]+ s/wall time of this invocation (masked) s/' "$1"
}

status=0
cd "$src"
for n in "${names[@]}"; do
  out="$work/$n"
  echo "== $n"
  code=0
  command_of "$n" "$out" || code=$?
  if [ $code -eq 1 ]; then  # a run failed that may not: the comparison shows where
    echo "FAIL: $n: vsclab exited with 1 (a run failed)" >&2
    status=1
  elif [ $code -ne 0 ]; then
    echo "FAIL: $n: vsclab exited with $code" >&2
    exit 2
  fi
  compared=0 skipped=0 differ=0
  while IFS= read -r f; do
    case "$f" in journal/* | */journal/*) skipped=$((skipped + 1)); continue ;; esac
    if [ $plots -eq 0 ] && [[ "$f" == *.png || "$f" == *.md || "$f" == */summary.json ||
      "$f" == summary.json ]]; then
      skipped=$((skipped + 1)); continue
    fi
    compared=$((compared + 1))
    ref="$src/docs/results/$n/$f" new="$out/$f"
    if [ ! -f "$new" ]; then
      echo "FAIL: docs/results/$n/$f: not regenerated" >&2; differ=$((differ + 1)); continue
    fi
    if [ "$n/$f" = robust_tuning/tuning.md ] || [ "$n/$f" = certified_design/tuning/tuning.md ]; then
      cmp -s <(masked "$ref") <(masked "$new") || {
        echo "FAIL: docs/results/$n/$f differs (wall times masked)" >&2; differ=$((differ + 1)); }
    else
      cmp -s "$ref" "$new" || { echo "FAIL: docs/results/$n/$f differs" >&2; differ=$((differ + 1)); }
    fi
  done < <(committed_files "$n")
  extra=$(comm -13 <(committed_files "$n" | sort) \
    <(cd "$out" && find . -type f | sed 's|^\./||' | sort) | wc -l)
  echo "$n: $compared committed file(s) compared, $differ differ; $skipped skipped;" \
       "$extra regenerated file(s) not committed (not compared)"
  [ $differ -eq 0 ] || status=1
done
exit $status
