#!/usr/bin/env python3
"""Compares two result folders of `vsclab run` (the same study, two builds or two paths).

    compare_results.py REF NEW [--rtol R] [--key NAME]... [--ignore PATTERN]...
    compare_results.py REF NEW --by-name [--rename OLD=NEW]... [--rtol R] [--key NAME]...

Every file of either folder must be in both (journal/ and figure images are ignored: the
journal holds wall times).

Default mode: files are compared byte for byte, except that in JSON files and CSV tables the
numbers of the keys or columns named by --key may differ by a relative R (default 0: equal).

--by-name: what both folders have is compared by name, so that a build that adds keys, metrics
or columns can be checked against one that did not have them. JSON objects are compared key by
key over the keys both have (the runs' `metrics` therefore metric by metric), lists element by
element; CSV files column by column over the columns both have, row by row; any other file line
by line. A key or column present on one side only is listed as information, not counted as a
difference. --rename OLD=NEW compares REF's key or column OLD with NEW's key or column NEW (a
renamed metric), wherever it appears.

Prints each difference and exits 1 if there is one, else prints a one-line summary.
"""
import argparse
import csv
import fnmatch
import io
import json
import math
import os
import re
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


class ByName:
    """The --by-name comparison: differences, and keys/columns present on one side only."""

    def __init__(self, renames, keys, rtol):
        self.renames = renames  # REF name -> NEW name
        self.keys, self.rtol = keys, rtol
        self.diffs = []
        self.one_side = {}  # (where, side) -> set of names, where with list indices as [*]

    def note_one_side(self, where, side, names):
        if names:
            self.one_side.setdefault((re.sub(r"\[\d+\]", "[*]", where), side), set()).update(names)

    def json(self, a, b, path):
        if isinstance(a, dict) and isinstance(b, dict):
            shared = []
            for k in a:
                kb = self.renames.get(k, k)
                if kb in b:
                    shared.append((k, kb))
            self.note_one_side(path, "ref", [k for k in a if self.renames.get(k, k) not in b])
            mapped = {kb for _, kb in shared}
            self.note_one_side(path, "new", [k for k in b if k not in mapped])
            for k, kb in shared:
                self.json(a[k], b[kb], f"{path}.{k}" if k == kb else f"{path}.{k}->{kb}")
        elif isinstance(a, list) and isinstance(b, list):
            if len(a) != len(b):
                self.diffs.append(f"{path}: lengths {len(a)} and {len(b)}")
                return
            for i, (x, y) in enumerate(zip(a, b)):
                self.json(x, y, f"{path}[{i}]")
        elif a != b or type(a) is not type(b):
            key = path.rsplit(".", 1)[-1].split("[")[0].split("->")[-1]
            numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in (a, b))
            if not (numbers and a == b) and not (
                key in self.keys and numbers and close(a, b, self.rtol)
            ):
                self.diffs.append(f"{path}: {a!r} != {b!r}")

    def csv(self, ta, tb, name):
        ra, rb = list(csv.reader(io.StringIO(ta))), list(csv.reader(io.StringIO(tb)))
        if not ra or not rb:
            if ra != rb:
                self.diffs.append(f"{name}: one side is empty")
            return
        ha, hb = ra[0], rb[0]
        cols = [(j, hb.index(self.renames.get(c, c))) for j, c in enumerate(ha)
                if self.renames.get(c, c) in hb]
        self.note_one_side(name, "ref", [c for c in ha if self.renames.get(c, c) not in hb])
        mapped = {hb[k] for _, k in cols}
        self.note_one_side(name, "new", [c for c in hb if c not in mapped])
        if len(ra) != len(rb):
            self.diffs.append(f"{name}: {len(ra) - 1} and {len(rb) - 1} rows")
            return
        for i, (x, y) in enumerate(zip(ra[1:], rb[1:]), start=2):
            for j, k in cols:
                u, v = (x[j] if j < len(x) else None), (y[k] if k < len(y) else None)
                if u == v:
                    continue
                try:
                    ok = ha[j] in self.keys and close(float(u), float(v), self.rtol)
                except (TypeError, ValueError):
                    ok = False
                if not ok:
                    self.diffs.append(f"{name}:{i}: column {ha[j]}: {u} != {v}")

    def text(self, ta, tb, name):
        la, lb = ta.splitlines(), tb.splitlines()
        if len(la) != len(lb):
            self.diffs.append(f"{name}: {len(la)} and {len(lb)} lines")
        for i, (x, y) in enumerate(zip(la, lb), start=1):
            if x != y:
                self.diffs.append(f"{name}:{i}:\n  - {x}\n  + {y}")

    def info_lines(self):
        out = []
        for (where, side), names in sorted(self.one_side.items()):
            out.append(f"info: {where}: only in {side.upper()}: {', '.join(sorted(names))}")
        return out


def read_renames(pairs):
    renames = {}
    for r in pairs:
        old, sep, new = r.partition("=")
        if not sep or not old or not new:
            sys.exit(f"--rename {r}: expected OLD=NEW")
        renames[old] = new
    return renames


def compare_exact(a, b, rel, args, diffs):
    """The default mode: bytes, or numbers of the --key keys and columns within --rtol."""
    if rel.endswith(".json") and args.key:
        compare_json(json.loads(a), json.loads(b), rel, set(args.key), args.rtol, diffs)
    elif rel.endswith(".csv") and args.key:
        compare_csv(a.decode(), b.decode(), rel, set(args.key), args.rtol, diffs)
    else:
        diffs.append(f"{rel}: bytes differ")


def compare_named(a, b, rel, c):
    """--by-name: JSON key by key, CSV column by column, other files line by line."""
    if rel.endswith(".json"):
        c.json(json.loads(a), json.loads(b), rel)
    elif rel.endswith(".csv"):
        c.csv(a.decode(), b.decode(), rel)
    else:
        c.text(a.decode(errors="replace"), b.decode(errors="replace"), rel)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ref")
    ap.add_argument("new")
    ap.add_argument("--rtol", type=float, default=0.0)
    ap.add_argument("--key", action="append", default=[])
    ap.add_argument("--ignore", action="append", default=["*.png"])
    ap.add_argument("--by-name", action="store_true",
                    help="compare JSON keys, metrics and CSV columns by name (see above)")
    ap.add_argument("--rename", action="append", default=[], metavar="OLD=NEW",
                    help="with --by-name: REF's key or column OLD is NEW's NEW")
    ap.add_argument("--max-shown", type=int, default=50, metavar="N",
                    help="print at most N differences (default 50)")
    args = ap.parse_args()
    if args.rename and not args.by_name:
        ap.error("--rename needs --by-name")
    fa, fb = files_of(args.ref, args.ignore), files_of(args.new, args.ignore)
    diffs = [f"only in {args.ref}: {f}" for f in sorted(fa - fb)]
    diffs += [f"only in {args.new}: {f}" for f in sorted(fb - fa)]
    named = ByName(read_renames(args.rename), set(args.key), args.rtol) if args.by_name else None
    same_bytes = 0
    for rel in sorted(fa & fb):
        with open(os.path.join(args.ref, rel), "rb") as f:
            a = f.read()
        with open(os.path.join(args.new, rel), "rb") as f:
            b = f.read()
        if a == b:
            same_bytes += 1
        elif named:
            compare_named(a, b, rel, named)
        else:
            compare_exact(a, b, rel, args, diffs)
    info = named.info_lines() if named else []
    diffs += named.diffs if named else []
    for line in info:
        print(line)
    limit = args.max_shown
    for d in diffs[:limit]:
        print(d)
    if len(diffs) > limit:
        print(f"... {len(diffs) - limit} more")
    n = len(fa & fb)
    kind = "the same by name" if args.by_name else "within the tolerance"
    print(f"{n} files compared: {same_bytes} byte-identical, {n - same_bytes} {kind}"
          if not diffs else f"{len(diffs)} difference(s)")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
