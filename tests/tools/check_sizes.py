#!/usr/bin/env python3
"""Checks the tree's size limits (issue #21): no source file over 500 lines and no function over
80. Prints each file or function beyond its limit as `path:line: ...` and exits 1 if there is one.

    check_sizes.py [--root SRC] [--max-file-lines 500] [--max-function-lines 80] [FILE ...]

Without FILEs, the files are the tracked sources of the tree (`git ls-files` in SRC): C++
(.cpp, .h, .inc), CMake (CMakeLists.txt, .cmake, .cmake.in), Python (.py) and shell (.sh and the
scripts of .ci/). Data, studies, results and the docs are not sources.

A function's lines run from the line of its name to the line of its closing brace, both counted.
- C++: every function definition, lambdas and the bodies of GoogleTest's TEST macros included,
  as Universal Ctags (Debian's universal-ctags) finds them with their end lines.
- Python: every `def` (the standard library's `ast`).
- Shell: every `name() {` at the start of a line, to the first `}` at the start of a line.
"""
import argparse
import ast
import json
import os
import re
import shutil
import subprocess
import sys

CXX = (".cpp", ".h", ".inc")
CMAKE = (".cmake", ".cmake.in")
SHELL_FUNCTION = re.compile(r"^([A-Za-z_][A-Za-z0-9_-]*)\s*\(\)\s*\{")


def kind_of(path):
    """'cxx', 'python', 'shell', 'cmake', or None for a file that is not a source."""
    name = os.path.basename(path)
    if path.endswith(CXX):
        return "cxx"
    if path.endswith(".py"):
        return "python"
    if name == "CMakeLists.txt" or path.endswith(CMAKE):
        return "cmake"
    if path.endswith(".sh") or (path.startswith(".ci/") and "." not in name):
        return "shell"
    return None


def tracked_sources(root):
    """The sources `git ls-files` lists; outside a git checkout, those under root but for
    hidden folders other than .ci/ and folders named build*."""
    p = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True)
    if p.returncode == 0:
        out = p.stdout.split("\n")
    else:
        out = []
        for d, dirs, files in os.walk(root):
            rel = os.path.relpath(d, root)
            dirs[:] = [x for x in dirs if not x.startswith("build") and
                       (not x.startswith(".") or (rel == "." and x == ".ci"))]
            out += [os.path.normpath(os.path.join(rel, f)) for f in files]
    return sorted(p for p in out if p and kind_of(p) and os.path.isfile(os.path.join(root, p)))


def universal_ctags():
    """The path of Universal Ctags (Debian's `ctags-universal`, or a `ctags` that is it), or None:
    Exuberant Ctags gives no end lines."""
    for name in ("ctags-universal", "ctags"):
        path = shutil.which(name)
        if path and "Universal Ctags" in subprocess.run([path, "--version"], capture_output=True,
                                                         text=True).stdout:
            return path
    return None


def cxx_functions(root, paths):
    """(path, line, name, lines) of every C++ function definition that ctags finds."""
    if not paths:
        return []
    ctags = universal_ctags()
    if not ctags:
        sys.exit("check_sizes.py: Universal Ctags (`ctags-universal` or `ctags`) is not on PATH; "
                 "install Debian's universal-ctags (.ci/install-deps does)")
    p = subprocess.run([ctags, "--language-force=C++", "--kinds-C++=f", "--fields=+ne",
                        "--output-format=json", "-o", "-"] + paths, cwd=root, capture_output=True,
                       text=True)
    if p.returncode != 0:
        sys.exit(f"check_sizes.py: ctags failed ({p.returncode}): {p.stderr.strip()}")
    out = []
    for row in p.stdout.splitlines():
        tag = json.loads(row)
        if tag.get("_type") == "tag" and tag.get("kind") == "function" and "end" in tag:
            out.append((tag["path"], tag["line"], tag["name"], tag["end"] - tag["line"] + 1))
    return out


def python_functions(root, path):
    with open(os.path.join(root, path), encoding="utf-8") as f:
        tree = ast.parse(f.read(), filename=path)
    return [(path, n.lineno, n.name, n.end_lineno - n.lineno + 1) for n in ast.walk(tree)
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def shell_functions(path, lines):
    out = []
    start = None
    for i, text in enumerate(lines, 1):
        m = SHELL_FUNCTION.match(text)
        if m and start is None:
            start = (i, m.group(1))
        elif start and text.startswith("}"):
            out.append((path, start[0], start[1], i - start[0] + 1))
            start = None
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")))
    ap.add_argument("--max-file-lines", type=int, default=500)
    ap.add_argument("--max-function-lines", type=int, default=80)
    ap.add_argument("files", nargs="*", help="paths relative to --root (default: the tree's)")
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    paths = a.files or tracked_sources(root)
    faults, functions = [], []
    for path in paths:
        with open(os.path.join(root, path), encoding="utf-8") as f:
            lines = f.read().split("\n")
        n = len(lines) - 1 if lines[-1] == "" else len(lines)
        if n > a.max_file_lines:
            faults.append(f"{path}:1: {n} lines, over {a.max_file_lines}")
        kind = kind_of(path)
        if kind == "python":
            functions += python_functions(root, path)
        elif kind == "shell":
            functions += shell_functions(path, lines)
    functions += cxx_functions(root, [p for p in paths if kind_of(p) == "cxx"])
    for path, line, name, n in sorted(functions):
        if n > a.max_function_lines:
            faults.append(f"{path}:{line}: function `{name}` has {n} lines, over "
                          f"{a.max_function_lines}")
    for f in faults:
        print(f)
    longest = max(functions, key=lambda r: r[3], default=None)
    print(f"size check: {len(paths)} files, {len(functions)} functions"
          + (f", the longest {longest[0]}:{longest[1]} `{longest[2]}` ({longest[3]} lines)"
             if longest else "")
          + (f"; {len(faults)} over the limits" if faults else "; none over the limits"))
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main())
