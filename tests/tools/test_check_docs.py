#!/usr/bin/env python3
"""Checks check_docs.py: the unmodified README.md and docs/ pass, and a copy of them with one
fault injected fails, naming the file, the line and the fault: a stale path, a `file:line` past
the file's end, a stale link or anchor, an unknown option in a `vsclab` command block, an unknown
subcommand, and an option left out of docs/cli.md.

    test_check_docs.py --vsclab PATH [--root SRC]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "check_docs.py")


def run_check(vsclab, root, docs):
    p = subprocess.run([sys.executable, TOOL, "--vsclab", vsclab, "--root", root, "--docs", docs],
                       capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def expect(cond, what, out):
    if not cond:
        print(f"FAILED: {what}\n{out}")
        sys.exit(1)


def copy_docs(root, into):
    shutil.copy(os.path.join(root, "README.md"), into)
    os.makedirs(os.path.join(into, "docs"))
    for n in os.listdir(os.path.join(root, "docs")):
        if n.endswith(".md"):
            shutil.copy(os.path.join(root, "docs", n), os.path.join(into, "docs"))


def append(path, text):
    """Appends `text` to the file; returns the line number of its first line."""
    with open(path, encoding="utf-8") as f:
        n = f.read().count("\n")
    with open(path, "a", encoding="utf-8") as f:
        f.write("\n" + text)
    return n + 2


def path_faults(injected):
    """Stale paths, bare file names and file:line references; output paths allowed."""
    # A stale repository path, in a code span.
    code, out, line = injected("docs/architecture.md", "See `core/src/no_such_file.h`.\n")
    expect(code == 1, "a stale path fails", out)
    expect(f"docs/architecture.md:{line}: `core/src/no_such_file.h`: no such file" in out,
           "the stale path is named with its line", out)

    # A bare source file name that no file of the tree has.
    code, out, line = injected("docs/metrics.md", "The accumulator (`no_such_accumulator.cpp`).\n")
    expect(code == 1 and f"docs/metrics.md:{line}: `no_such_accumulator.cpp`: no file of this "
           "name" in out, "a stale bare file name fails", out)

    # A file:line reference past the end of the file.
    code, out, line = injected("README.md", "The loop is at `core/src/chain.h:99999`.\n")
    expect(code == 1, "a line past the end fails", out)
    expect(f"README.md:{line}: `core/src/chain.h:99999`: core/src/chain.h has" in out,
           "the bad file:line is named", out)

    # A file:line-line range whose lines exist passes, in a link too.
    code, out, _ = injected("README.md", "See `core/src/chain.h:1-2` and "
                            "[the loop](core/src/chain.h#L1-L2).\n")
    expect(code == 0, "an existing line range passes", out)

    # Output paths are not repository paths (the allow-rule).
    code, out, _ = injected("docs/sweeps.md", "Written to `results/robustness/summary.json` and "
                            "`/tmp/out/report.md`; built in `build/studies/vsclab`.\n")
    expect(code == 0, "output and build paths are allowed", out)


def link_faults(injected):
    """Stale links and anchors, on another page and on the same page."""
    # A stale link, relative to the page.
    code, out, line = injected("docs/sweeps.md", "See [the old page](no_such_page.md).\n")
    expect(code == 1 and f"docs/sweeps.md:{line}: link `no_such_page.md`" in out,
           "a stale link fails", out)

    # An anchor that no heading has, on another page and on the same page.
    code, out, line = injected("docs/cli.md", "See [threads](sweeps.md#threads), "
                               "[gone](sweeps.md#no-such-heading) and [here](#no-such-either).\n")
    expect(code == 1 and f"docs/cli.md:{line}: link `sweeps.md#no-such-heading`: docs/sweeps.md "
           "has no heading" in out, "a stale anchor fails", out)
    expect(f"docs/cli.md:{line}: link `#no-such-either`: docs/cli.md has no heading" in out,
           "a stale anchor on the same page fails", out)
    expect("sweeps.md#threads`" not in out, "an existing anchor passes", out)



def command_faults(injected):
    """Unknown options, another subcommand's option, an unknown subcommand, a missing study."""
    # An unknown option in a vsclab command of a code block.
    code, out, line = injected("docs/tuning.md", "```sh\nbuild/studies/vsclab run "
                               "studies/paper.toml --no-such-flag\n```\n")
    expect(code == 1, "an unknown option fails", out)
    expect(f"docs/tuning.md:{line + 1}: `--no-such-flag` is not an option of `vsclab run`" in out,
           "the unknown option is named", out)

    # An option of another subcommand: --no-ensemble is run's, not analyze's.
    code, out, line = injected("docs/chattering.md", "```sh\nvsclab analyze "
                               "studies/chattering.toml --no-ensemble\n```\n")
    expect(code == 1 and f"docs/chattering.md:{line + 1}: `--no-ensemble` is not an option of "
           "`vsclab analyze`" in out, "another subcommand's option fails", out)

    # An unknown subcommand, and a study file that does not exist.
    code, out, line = injected("docs/study-files.md", "```sh\nvsclab simulate studies/paper.toml"
                               "\nvsclab run studies/no_such_study.toml\n```\n")
    expect(code == 1 and f"docs/study-files.md:{line + 1}: `simulate` is not a subcommand" in out,
           "an unknown subcommand fails", out)
    expect(f"docs/study-files.md:{line + 2}: `studies/no_such_study.toml`: no such file" in out,
           "a missing study file fails", out)



def coverage_faults(vsclab, root):
    """Two faults in one copy (one run of the check, for the test's time): an option of the CLI
    that docs/cli.md no longer names; and study-file keys the loader accepts that study-files.md
    leaves out, `tune` of the allowed top-level keys and `seed` of the [[sweep]] key table."""
    d = tempfile.mkdtemp()
    copy_docs(root, d)
    cli = os.path.join(d, "docs", "cli.md")
    with open(cli, encoding="utf-8") as f:
        text = f.read()
    with open(cli, "w", encoding="utf-8") as f:
        f.write(text.replace("--no-ensemble", "--no-lanes"))
    page = os.path.join(d, "docs", "study-files.md")
    with open(page, encoding="utf-8") as f:
        text = f.read()
    expect("`report`, `tune`,\n" in text and "\n| `seed` | integer ≥ 0, default `[study] seed`"
           in text, "study-files.md has the lines the injection removes", "")
    with open(page, "w", encoding="utf-8") as f:
        f.write(text.replace("`report`, `tune`,\n", "`report`,\n").replace(
            "\n| `seed` | integer ≥ 0, default `[study] seed`", "\n| `sed` | integer ≥ 0, default"))
    code, out = run_check(vsclab, root, d)
    shutil.rmtree(d)
    expect(code == 1 and "`--no-ensemble` of `vsclab run` (its --help) is not named" in out,
           "an option missing from cli.md fails", out)
    expect("`tune`, a top-level key the loader accepts (studies/src/study/study_file.cpp), is "
           "missing from its list of allowed top-level keys" in out,
           "a top-level key missing from study-files.md fails", out)
    expect("`seed`, a sweep key the loader accepts (studies/src/sweeps/sweep_config.cpp), is "
           "missing from the [[sweep]] key table" in out, "a sweep key missing fails", out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vsclab", required=True)
    ap.add_argument("--root", default=os.path.normpath(os.path.join(HERE, "..", "..")))
    a = ap.parse_args()
    root = os.path.abspath(a.root)

    code, out = run_check(a.vsclab, root, root)
    expect(code == 0 and out.startswith("docs check: "), "the tree as it is passes", out)

    def injected(page, text):
        """A fresh copy of the docs with `text` appended to `page`: the check's exit code, its
        output and the line of the injection."""
        d = tempfile.mkdtemp()
        copy_docs(root, d)
        line = append(os.path.join(d, page), text)
        code, out = run_check(a.vsclab, root, d)
        shutil.rmtree(d)
        return code, out, line

    path_faults(injected)
    link_faults(injected)
    command_faults(injected)
    coverage_faults(a.vsclab, root)
    print("check_docs.py: every injected fault found, the tree as it is passes")


if __name__ == "__main__":
    main()
