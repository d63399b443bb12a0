#!/usr/bin/env python3
"""Checks check_sizes.py: the tree as it is passes, and files written beyond a limit fail, each
named with its line: a file of 501 lines, and functions of 81 lines in every form the check
reads (a C++ free function, a member function defined in its class, a template, a lambda, a
GoogleTest TEST body, a Python def, a shell function). Functions and files at the limits, 80 and
500 lines, pass.

    test_check_sizes.py [--root SRC]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "check_sizes.py")


def run_check(root, files=()):
    p = subprocess.run([sys.executable, TOOL, "--root", root] + list(files), capture_output=True,
                       text=True)
    return p.returncode, p.stdout + p.stderr


def expect(cond, what, out):
    if not cond:
        print(f"FAILED: {what}\n{out}")
        sys.exit(1)


def body(n, indent="  ", statement="x += 1;"):
    """n − 2 lines of statements: with its first and last lines, a function of n lines."""
    return "".join(f"{indent}{statement}\n" for _ in range(n - 2))


def cxx_source(n):
    """Five C++ functions of n lines each, and one of n + 3 that holds the lambda."""
    parts = [
        "int free_function(int x) {\n" + body(n) + "}\n",
        "struct S {\n  int member(int x) const {\n" + body(n, "    ") + "  }\n};\n",
        "template <class T>\nT templated(T x) {\n" + body(n) + "}\n",
        "int with_lambda() {\n  const auto f = [](int x) {\n" + body(n - 1, "    ") +
        "    return x;\n  };\n  return f(1);\n}\n",
        "TEST(Suite, Name) {\n  int x = 0;\n" + body(n - 1) + "}\n",
    ]
    return "#include <gtest/gtest.h>\n" + "\n".join(parts)


def injected(n):
    """A directory with the forms of functions of n lines and a file of n + 420 lines; the
    check's exit code and output on them."""
    d = tempfile.mkdtemp()
    files = {
        "a.cpp": cxx_source(n),
        "b.py": "def long_def(x):\n" + body(n, "    ", "x += 1") + "    return x\n",
        "c.sh": "long_fn() {\n" + body(n, "  ", "echo x") + "}\n",
        "d.h": "// a header\n" * (n + 420),
    }
    for name, text in files.items():
        with open(os.path.join(d, name), "w", encoding="utf-8") as f:
            f.write(text)
    code, out = run_check(d, list(files))
    shutil.rmtree(d)
    return code, out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--root", default=os.path.normpath(os.path.join(HERE, "..", "..")))
    a = ap.parse_args()

    code, out = run_check(os.path.abspath(a.root))
    expect(code == 0 and "none over the limits" in out, "the tree as it is passes", out)

    cxx = cxx_source(81).split("\n")

    def at(text):
        """`a.cpp:LINE`, the line of the injected C++ that holds `text`."""
        return "a.cpp:%d:" % next(i for i, s in enumerate(cxx, 1) if text in s)

    code, out = injected(81)
    expect(code == 1, "files beyond the limits fail", out)
    for line in [at("free_function(") + " function `free_function` has 81 lines",
                 at("member(") + " function `member` has 81 lines",
                 at("templated(") + " function `templated` has 81 lines",
                 at("with_lambda(") + " function `with_lambda` has 84 lines",
                 at("[](int x)") + " function `__anon",  # the lambda, as ctags names it
                 at("TEST(") + " function `TEST` has 81 lines",
                 "b.py:1: function `long_def` has 81 lines",
                 "c.sh:1: function `long_fn` has 81 lines",
                 "d.h:1: 501 lines, over 500"]:
        expect(line in out, f"the check names `{line}`", out)

    code, out = injected(80)
    # The function holding the lambda has 3 lines more than its lambda.
    expect(code == 1 and out.count(" over 80") == 1 and "`with_lambda` has 83 lines" in out,
           "functions of 80 lines and a file of 500 pass", out)
    print("check_sizes.py: every file and function beyond its limit found, the tree passes")


if __name__ == "__main__":
    main()
