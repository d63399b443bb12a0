#!/usr/bin/env python3
"""Compares two result folders of `vsclab run` (the same study, two builds or two paths).

    compare_results.py REF NEW [--rtol R] [--key NAME]... [--ignore PATTERN]...

Every file of either folder must be in both (journal/ and figure images are ignored: the
journal holds wall times). Files are compared byte for byte, except that in JSON files and CSV
tables the numbers of the keys or columns named by --key may differ by a relative R (default
0: equal). Prints each difference and exits 1 if there is one, else prints a one-line summary.
"""
import argparse
import csv
import fnmatch
import io
import json
import math
import os
import sys


def files_of(root, ignore):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            rel = os.path.relpath(os.path.join(d, n), root)
            if rel.split(os.sep)[0] == "journal" or any(fnmatch.fnmatch(rel, p) for p in ignore):
                continue
            out.add(rel)
    return out


def close(a, b, rtol):
    if a == b:
        return True
    if isinstance(a, str) or isinstance(b, str):
        return False
    if math.isnan(a) and math.isnan(b):
        return True
    return abs(a - b) <= rtol * max(abs(a), abs(b))


def compare_json(a, b, path, keys, rtol, diffs):
    if isinstance(a, dict) and isinstance(b, dict):
        if list(a) != list(b):
            diffs.append(f"{path}: keys differ")
            return
        for k in a:
            compare_json(a[k], b[k], f"{path}.{k}", keys, rtol, diffs)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diffs.append(f"{path}: lengths {len(a)} and {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            compare_json(x, y, f"{path}[{i}]", keys, rtol, diffs)
    elif a != b:
        key = path.rsplit(".", 1)[-1].split("[")[0]
        numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (a, b))
        if not (key in keys and numbers and close(a, b, rtol)):
            diffs.append(f"{path}: {a!r} != {b!r}")


def compare_csv(ta, tb, name, keys, rtol, diffs):
    ra, rb = list(csv.reader(io.StringIO(ta))), list(csv.reader(io.StringIO(tb)))
    if len(ra) != len(rb) or (ra and ra[0] != rb[0]):
        diffs.append(f"{name}: header or row count differ")
        return
    header = ra[0] if ra else []
    for i, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=2):
        for j, (u, v) in enumerate(zip(x, y)):
            if u == v:
                continue
            col = header[j] if j < len(header) else str(j)
            try:
                ok = col in keys and close(float(u), float(v), rtol)
            except ValueError:
                ok = False
            if not ok:
                diffs.append(f"{name}:{i}: column {col}: {u} != {v}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ref")
    ap.add_argument("new")
    ap.add_argument("--rtol", type=float, default=0.0)
    ap.add_argument("--key", action="append", default=[])
    ap.add_argument("--ignore", action="append", default=["*.png"])
    args = ap.parse_args()
    fa, fb = files_of(args.ref, args.ignore), files_of(args.new, args.ignore)
    diffs = [f"only in {args.ref}: {f}" for f in sorted(fa - fb)]
    diffs += [f"only in {args.new}: {f}" for f in sorted(fb - fa)]
    same_bytes = 0
    for rel in sorted(fa & fb):
        with open(os.path.join(args.ref, rel), "rb") as f:
            a = f.read()
        with open(os.path.join(args.new, rel), "rb") as f:
            b = f.read()
        if a == b:
            same_bytes += 1
        elif rel.endswith(".json") and args.key:
            compare_json(json.loads(a), json.loads(b), rel, set(args.key), args.rtol, diffs)
        elif rel.endswith(".csv") and args.key:
            compare_csv(a.decode(), b.decode(), rel, set(args.key), args.rtol, diffs)
        else:
            diffs.append(f"{rel}: bytes differ")
    for d in diffs[:50]:
        print(d)
    if len(diffs) > 50:
        print(f"... {len(diffs) - 50} more")
    n = len(fa & fb)
    print(f"{n} files compared: {same_bytes} byte-identical, {n - same_bytes} within the tolerance"
          if not diffs else f"{len(diffs)} difference(s)")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
