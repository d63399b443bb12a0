#!/usr/bin/env python3
"""Checks that README.md and docs/*.md (not docs/results/**) describe the tree they ship with.

    check_docs.py --vsclab PATH [--root SRC] [--docs DIR] [--verbose]

--root is the source tree (default: two folders above this script). --docs is the folder whose
README.md and docs/*.md are read (default: the root); the self-test checks a modified copy this
way. --vsclab is the built `vsclab` program: its `--help` outputs are the CLI's definitions.

Three checks, each problem printed as `FILE:LINE: message`; the exit code is 1 if there is one.

1. Repository paths. Outside code blocks (fenced, or indented by 4 spaces after a blank line),
   every inline code span (`...`) and every markdown link target ([text](target),
   ![alt](target)) is read. A link target is relative to the page that holds it; a code span is
   relative to the repository root. A code span is a path candidate when it is one word of the
   characters [A-Za-z0-9_.+-/*], optionally followed by `:LINE` or `:LINE-LINE`, and it holds a
   `/` or ends in a file extension. `X.h/.cpp` stands for `X.h` and `X.cpp`. A candidate is then:
   - not a repository path, and not checked, when it is absolute or starts with `../` (outside
     the repository), or when it starts with `results/` or `build/` (or `build-NAME/`): the
     output folder that `vsclab run` writes by default and the build trees, neither of them
     committed (.gitignore). This is the allow-rule for output paths;
   - rooted, when its first component is an entry of the repository's top folder (`core`,
     `docs`, `studies`, `.ci`, `README.md`, ...): it must exist; with a `*` it is a glob that must
     match something;
   - a path with folders that is not rooted (`vsclab/core/catalog.h`, an include path): checked
     only when it names a file (its last component has an extension), which must be the end of
     some file's path in the tree. A folder that is not rooted (`journal/`, `figures/`) is an
     output folder of a study and is not checked;
   - a bare file name (`chain.h`): checked only when its extension is that of a source file of
     this repository (SOURCE_EXTENSIONS): a file of that name must exist somewhere in the tree,
     unless it is in GENERATED (files that the build writes). Bare names of other types
     (`summary.json`, `report.md`, `tuned.toml`) are mostly files that a study writes, and are
     not checked.
   A `:LINE` or `:LINE-LINE` suffix (in a link: `#LN` or `#LN-LM`) must name lines that exist.
   A link's anchor into a markdown page (`sweeps.md#threads`, `#file-paths`) must be the anchor
   of one of its headings, made as GitHub makes it: lower case, every character that is not a
   letter, digit, `_`, `-` or space dropped, spaces turned into `-`, and `-1`, `-2`, ... added
   to repeated ones.
   The tree is walked on disk, without .git, the top-level build*/ and results/ folders and
   examples/*/build/ (the ignored folders).

2. Commands. In every code block that is not C++, TOML, CMake, JSON, CSV or Python (by the
   fence's info string; an indented block counts as shell), and in every inline code span that
   starts with `vsclab `, each shell command (split at `&&`, `||`, `;` and `|`; `\\` continues
   a line; `# ...` is a comment) whose program is `vsclab` or a path ending in `/vsclab` (after
   `$ `, VAR=value assignments, `do`/`then`/`else`/`time` and an `mpirun`/`mpiexec` with its
   options; a synopsis's `[`, `]` and `...` are dropped) is parsed against the CLI's own
   `--help` output: the subcommand must exist, each option must be an option of that subcommand
   or a global one (with its value when it takes one), the positionals must not exceed the
   subcommand's, a positional with a fixed set of values must be one of them, and a positional
   that is a rooted repository path must exist.
   A word in capitals (`STUDY`, `KIND`) or in angle brackets (`<study.toml>`) is a placeholder:
   it passes for any positional, and a placeholder subcommand ends the check of its command.
   A command of a code block must also be complete: a subcommand, and its required positionals
   (unless `--help`); an inline span may name a subcommand or option alone (`vsclab describe`).

3. The CLI reference. docs/cli.md must have a section (a `## ` heading) titled with
   `vsclab NAME` for every subcommand NAME of `vsclab --help`, which names each of its aliases,
   positionals and options (long and short forms; -h/--help only in the global section), and a
   `## Global options` section naming every global option.

On success it prints `docs check: N files, M paths, K commands checked`. Python 3.8 or later,
standard library only.
"""
import argparse
import os
import sys

from docs_check.commands import check_command, check_reference, read_cli, shell_commands
from docs_check.commands import vsclab_invocations
from docs_check.markdown import Problems, code_spans, links, markdown_files, split_blocks
from docs_check.paths import Tree, check_code_span, check_link
from docs_check.study_keys import check_study_keys

# Fenced blocks in these languages hold no shell commands.
NOT_SHELL = {"cpp", "c++", "c", "toml", "cmake", "json", "csv", "python", "py", "gnuplot"}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description="Checks README.md and docs/*.md against the tree.")
    ap.add_argument("--vsclab", required=True, help="the built vsclab program")
    ap.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")))
    ap.add_argument("--docs", help="the folder of README.md and docs/ (default: the root)")
    ap.add_argument("--verbose", action="store_true", help="print every path and command checked")
    a = ap.parse_args()
    tree = Tree(os.path.abspath(a.root), os.path.abspath(a.docs or a.root))
    glob_cmd, commands = read_cli(a.vsclab)
    problems = Problems(a.verbose)
    n_paths = n_commands = 0
    pages = markdown_files(tree.docs_root)
    for page in pages:
        with open(os.path.join(tree.docs_root, page), encoding="utf-8") as f:
            text = f.read()
        for block in split_blocks(text):
            if block[0] == "text":
                _, no, line = block
                for span in code_spans(line):
                    n_paths += check_code_span(tree, span, (page, no), problems)
                    if span.startswith("vsclab "):
                        for args in vsclab_invocations(span) or []:
                            n_commands += 1
                            check_command(tree, glob_cmd, commands, args, (page, no), problems,
                                          whole=False)
                for target in links(line):
                    n_paths += check_link(tree, page, target, (page, no), problems)
            else:  # a code block
                _, start, info, body = block
                lang = info.split()[0].lower() if info else ""
                if lang in NOT_SHELL:
                    continue
                for no, cmd in shell_commands(body):
                    invocations = vsclab_invocations(cmd)
                    if invocations is None:
                        continue
                    for args in invocations:
                        n_commands += 1
                        check_command(tree, glob_cmd, commands, args, (page, no), problems)
    check_reference(tree, glob_cmd, commands, problems)
    check_study_keys(tree, problems)
    if problems.items:
        print("\n".join(problems.items))
        return 1
    print(f"docs check: {len(pages)} files, {n_paths} paths, {n_commands} commands checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
