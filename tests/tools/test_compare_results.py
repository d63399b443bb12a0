#!/usr/bin/env python3
"""Checks compare_results.py on small result folders: the default byte mode, and --by-name with
keys and columns on one side only, renamed metrics, tolerances and differences that must be
found."""
import json
import os
import subprocess
import sys
import tempfile

TOOL = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compare_results.py")


def write(root, files):
    for rel, text in files.items():
        path = os.path.join(root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text if isinstance(text, str) else json.dumps(text))


def compare(ref, new, *options):
    p = subprocess.run([sys.executable, TOOL, ref, new, *options], capture_output=True, text=True)
    return p.returncode, p.stdout


def expect(cond, what, out):
    if not cond:
        print(f"FAILED: {what}\n{out}")
        sys.exit(1)


def main():
    with tempfile.TemporaryDirectory() as d:
        ref, new = os.path.join(d, "ref"), os.path.join(d, "new")
        write(ref, {
            "summary.json": {"runs": [{"name": "a", "metrics": {"max_force": 1.5, "rms": 0.25,
                                                                "gone": 7}}], "old_key": 1},
            "a.csv": "t,y,max_force\n0,1,2\n1,3,4\n",
            "report.md": "| a | 1 |\n",
            "journal/runs-0.jsonl": "ignored\n",
        })
        write(new, {
            "summary.json": {"new_key": 2, "runs": [{"name": "a", "metrics": {
                "rms": 0.25, "max_output": 1.5, "sigma": 9}}]},
            "a.csv": "t,sigma,y,max_output\n0,5,1,2\n1,6,3,4\n",
            "report.md": "| a | 1 |\n",
            "journal/runs-0.jsonl": "other\n",
        })
        # Default mode: the files differ as bytes.
        code, out = compare(ref, new)
        expect(code == 1 and "summary.json: bytes differ" in out, "bytes differ", out)
        # By name, with the rename: the same; what one side has alone is information.
        code, out = compare(ref, new, "--by-name", "--rename", "max_force=max_output")
        expect(code == 0, "the same by name", out)
        expect("info: summary.json: only in NEW: new_key" in out, "new key listed", out)
        expect("info: summary.json: only in REF: old_key" in out, "old key listed", out)
        expect("info: summary.json.runs[*].metrics: only in NEW: sigma" in out, "new metric", out)
        expect("info: summary.json.runs[*].metrics: only in REF: gone" in out, "old metric", out)
        expect("info: a.csv: only in NEW: sigma" in out, "new column", out)
        expect("3 files compared: 1 byte-identical, 2 the same by name" in out, "summary", out)
        # Without the rename, the renamed metric and column are on one side each, not compared.
        code, out = compare(ref, new, "--by-name")
        expect(code == 0 and "only in REF: gone, max_force" in out, "not renamed", out)
        # A changed value, cell and line are differences, named exactly.
        write(new, {
            "summary.json": {"runs": [{"name": "a", "metrics": {"rms": 0.2500001,
                                                                "max_output": None}}]},
            "a.csv": "t,y,max_output\n0,1,2\n1,3.5,4\n",
            "report.md": "| a | 2 |\n",
        })
        code, out = compare(ref, new, "--by-name", "--rename", "max_force=max_output")
        expect(code == 1, "differences found", out)
        expect("summary.json.runs[0].metrics.rms: 0.25 != 0.2500001" in out, "value", out)
        expect("summary.json.runs[0].metrics.max_force->max_output: 1.5 != None" in out,
               "renamed value", out)
        expect("a.csv:3: column y: 3 != 3.5" in out, "cell", out)
        expect("report.md:1:\n  - | a | 1 |\n  + | a | 2 |" in out, "line", out)
        expect("4 difference(s)" in out, "count", out)
        # --key with --rtol accepts a named key within the tolerance, and only that key.
        code, out = compare(ref, new, "--by-name", "--rename", "max_force=max_output", "--key",
                            "rms", "--rtol", "1e-6")
        expect("metrics.rms" not in out and "3 difference(s)" in out, "tolerance", out)
        # A file on one side only is a difference in both modes.
        write(new, {"extra.json": {}})
        code, out = compare(ref, new, "--by-name")
        expect(code == 1 and f"only in {new}: extra.json" in out, "extra file", out)
    print("compare_results.py: all checks passed")


if __name__ == "__main__":
    main()
