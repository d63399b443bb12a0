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
import glob
import os
import re
import shlex
import subprocess
import sys

# Extensions of this repository's source files: a bare file name with one of them is looked up.
SOURCE_EXTENSIONS = {"h", "cpp", "inc", "cmake", "py", "sh", "in"}
# Files that the build writes (not in the source tree), named bare in the docs.
GENERATED = {
    "version.h": "core/version.h.in, configured into the build tree",
    "vsclabConfig.cmake": "cmake/vsclabConfig.cmake.in, configured into the build tree",
    "vsclabConfigVersion.cmake": "written by write_basic_package_version_file",
    "register_controllers.cpp": "written by vsclab_generate_registration()",
    "register_plants.cpp": "written by vsclab_generate_registration()",
    "register_core.cpp": "written by vsclab_generate_registration()",
}
# Fenced blocks in these languages hold no shell commands.
NOT_SHELL = {"cpp", "c++", "c", "toml", "cmake", "json", "csv", "python", "py", "gnuplot"}

PATH_WORD = re.compile(r"(?P<path>[A-Za-z0-9_.+\-/*]+?)(?::(?P<l1>\d+)(?:-(?P<l2>\d+))?)?")
EXTENSION = re.compile(r"\.[A-Za-z][A-Za-z0-9]{0,5}$")
LINK = re.compile(r"!?\[[^\]]*\]\(([^()\s]*)\)")
LINK_LINES = re.compile(r"L(\d+)(?:-L?(\d+))?")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")


class Problems:
    def __init__(self, verbose=False):
        self.items, self.verbose = [], verbose

    def seen(self, file, line, what):
        if self.verbose:
            print(f"{file}:{line}: checked {what}")

    def add(self, file, line, message):
        self.items.append(f"{file}:{line}: {message}")


# --------------------------------------------------------------------------------------------
# Markdown reading


def markdown_files(docs_root):
    names = ["README.md"] if os.path.isfile(os.path.join(docs_root, "README.md")) else []
    names += sorted("docs/" + n for n in os.listdir(os.path.join(docs_root, "docs"))
                    if n.endswith(".md"))
    return names


def split_blocks(text):
    """Yields ('text', line_no, line) for prose lines and ('code', start_line, info, lines) for
    code blocks (lines as (line_no, text)): fenced blocks, with their info string, and indented
    ones (4 spaces or more after a blank line; info "")."""
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        m = re.match(r"^(\s*)(`{3,}|~{3,})(.*)$", lines[i])
        if m:
            fence, info, start = m.group(2), m.group(3).strip(), i + 1
            body = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith(fence):
                body.append((i + 1, lines[i]))
                i += 1
            yield ("code", start, info, body)
            i += 1
            continue
        indented = lines[i].startswith("    ") and lines[i].strip()
        if indented and (i == 0 or not lines[i - 1].strip()):
            start, body = i + 1, []
            while i < len(lines) and (lines[i].startswith("    ") or not lines[i].strip()):
                body.append((i + 1, lines[i]))
                i += 1
            yield ("code", start, "", body)
            continue
        yield ("text", i + 1, lines[i])
        i += 1


def code_spans(line):
    return [m.group(2).strip() for m in CODE_SPAN.finditer(line)]


def links(line):
    prose = CODE_SPAN.sub("", line)  # a link written inside code is not a link
    return [m.group(1) for m in LINK.finditer(prose)]


# --------------------------------------------------------------------------------------------
# The tree


class Tree:
    def __init__(self, root, docs_root):
        self.root, self.docs_root = root, docs_root
        self.top = {n for n in os.listdir(root) if n != ".git" and not ignored_top(n)}
        self.top |= {"docs", "README.md"}
        self.files = []
        for d, dirs, names in os.walk(root):
            rel = os.path.relpath(d, root)
            if rel == ".":
                dirs[:] = [x for x in dirs if x != ".git" and not ignored_top(x)]
            elif re.fullmatch(r"examples/[^/]+", rel):
                dirs[:] = [x for x in dirs if x != "build"]
            for n in names:
                self.files.append(os.path.normpath(os.path.join(rel, n)).replace(os.sep, "/"))
        self.basenames = {f.rsplit("/", 1)[-1] for f in self.files}

    def real(self, rel):
        """The file on disk of a repository path: the checked pages from --docs, the rest from
        --root."""
        if rel == "README.md" or re.fullmatch(r"docs/[^/]+\.md", rel):
            return os.path.join(self.docs_root, rel)
        return os.path.join(self.root, rel)

    def exists(self, rel):
        return os.path.exists(self.real(rel.rstrip("/") or "."))

    def glob(self, rel):
        return glob.glob(os.path.join(self.root, rel))

    def has_suffix(self, rel):
        return any(f == rel or f.endswith("/" + rel) for f in self.files)


def ignored_top(name):
    return name == "results" or name == "build" or name.startswith("build-")


def line_count(path):
    with open(path, "rb") as f:
        data = f.read()
    return data.count(b"\n") + (0 if data.endswith(b"\n") or not data else 1)


def check_lines(tree, rel, l1, l2, where, problems):
    if l1 is None:
        return
    path = tree.real(rel)
    if not os.path.isfile(path):
        problems.add(*where, f"`{rel}`: a line reference needs a file")
        return
    first, last = int(l1), int(l2 if l2 is not None else l1)
    n = line_count(path)
    if first < 1 or last < first or last > n:
        problems.add(*where, f"`{rel}:{l1}{'-' + l2 if l2 else ''}`: {rel} has {n} lines")


def check_code_span(tree, span, where, problems):
    """Returns the number of paths checked (0 if the span is not a path candidate)."""
    m = PATH_WORD.fullmatch(span)
    if not m:
        return 0
    path, l1, l2 = m.group("path"), m.group("l1"), m.group("l2")
    last = path.rstrip("/").rsplit("/", 1)[-1]
    if "/" not in path and not EXTENSION.search(last):
        return 0
    if path.startswith("./"):
        path = path[2:]
    # Allow-rule: not repository paths (outside the tree; outputs and build trees, .gitignore).
    if path.startswith("/") or path.startswith("../"):
        return 0
    first = path.split("/", 1)[0]
    if "/" in path and (first == "results" or ignored_top(first)):
        return 0
    pair = re.fullmatch(r"(.*)\.(\w+)/\.(\w+)", path)  # X.h/.cpp
    paths = [f"{pair.group(1)}.{pair.group(2)}", f"{pair.group(1)}.{pair.group(3)}"] if pair \
        else [path]
    checked = 0
    for p in paths:
        first = p.split("/", 1)[0]
        name = p.rstrip("/").rsplit("/", 1)[-1]
        if first in tree.top and ("/" in p or first == p):
            checked += 1
            problems.seen(*where, f"path `{p}`")
            if "*" in p:
                if not tree.glob(p):
                    problems.add(*where, f"`{p}`: no file of the repository matches")
            elif not tree.exists(p):
                problems.add(*where, f"`{p}`: no such file or folder in the repository")
            else:
                check_lines(tree, p, l1, l2, where, problems)
        elif "/" in p:
            if p.endswith("/") or "*" in p or not EXTENSION.search(name):
                continue  # an output folder or pattern of a study (journal/, figures/*.png)
            checked += 1
            problems.seen(*where, f"path ending `{p}`")
            if not tree.has_suffix(p):
                problems.add(*where, f"`{p}`: no file of the repository ends with this path")
        else:
            ext = EXTENSION.search(name).group(0)[1:]
            if name.startswith(".") or ext not in SOURCE_EXTENSIONS or name in GENERATED:
                continue
            checked += 1
            problems.seen(*where, f"file name `{p}`")
            if name not in tree.basenames:
                problems.add(*where, f"`{p}`: no file of this name in the repository")
    return checked


def heading_anchors(path):
    """The anchors of a markdown file's headings (GitHub's rule, see the docstring)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    seen, out = {}, set()
    for block in split_blocks(text):
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", block[2]) if block[0] == "text" else None
        if not m:
            continue
        slug = re.sub(r"[^\w\- ]", "", m.group(1).lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def check_link(tree, page, target, where, problems):
    if not target or re.match(r"^[a-z][a-z0-9+.-]*:", target):
        return 0
    if not re.fullmatch(r"[A-Za-z0-9_.+\-/#%~]+", target):
        return 0  # not a link target (markdown-looking text such as [x](z/μ) in a formula)
    path, _, anchor = target.partition("#")
    rel = os.path.normpath(os.path.join(os.path.dirname(page), path or os.path.basename(page)))
    rel = rel.replace(os.sep, "/")
    problems.seen(*where, f"link `{target}`")
    if rel.startswith("../") or rel == "..":
        problems.add(*where, f"link `{target}` leaves the repository")
        return 1
    if not tree.exists(rel):
        problems.add(*where, f"link `{target}`: no such file or folder ({rel})")
        return 1
    m = LINK_LINES.fullmatch(anchor)
    if m and not rel.endswith(".md"):
        check_lines(tree, rel, m.group(1), m.group(2), where, problems)
    elif anchor and rel.endswith(".md") and os.path.isfile(tree.real(rel)):
        if anchor not in heading_anchors(tree.real(rel)):
            problems.add(*where, f"link `{target}`: {rel} has no heading with the anchor "
                                 f"#{anchor}")
    return 1


# --------------------------------------------------------------------------------------------
# The CLI's definitions, from its --help


class Option:
    def __init__(self, names, takes_value):
        self.names, self.takes_value = names, takes_value


class Command:
    def __init__(self, name):
        self.name, self.aliases, self.options, self.positionals = name, [], [], []

    def option(self, name):
        for o in self.options:
            if name in o.names:
                return o
        return None


def help_text(vsclab, *args):
    p = subprocess.run([vsclab, *args, "--help"], capture_output=True, text=True, timeout=30)
    if p.returncode != 0:
        sys.exit(f"check_docs: `{vsclab} {' '.join(args)} --help` exited {p.returncode}")
    return p.stdout


def sections(text):
    out, current = {}, None
    for line in text.split("\n"):
        m = re.fullmatch(r"([A-Z][A-Za-z]*):", line.strip()) if not line.startswith(" ") else None
        if m:
            current = m.group(1)
            out[current] = []
        elif current and line.strip():
            out[current].append(line)
    return out


def parse_options(lines, cmd):
    for line in lines:
        m = re.match(r"^  (-\S+)(?: (\S.*?))?(?:\s{2,}\S.*)?$", line)
        if m:
            names = m.group(1).split(",")
            cmd.options.append(Option(names, bool(m.group(2))))


def parse_positionals(lines, cmd):
    for line in lines:
        m = re.match(r"^  ([A-Za-z_]\S*)(?: (\S.*?))?(?:\s{2,}\S.*)?$", line)
        if m:
            kind = m.group(2) or ""
            choices = re.search(r"\{([^}]*)\}", kind)
            cmd.positionals.append({"name": m.group(1), "required": "REQUIRED" in kind,
                                    "choices": choices.group(1).split(",") if choices else None})


def read_cli(vsclab):
    top = sections(help_text(vsclab))
    glob_cmd = Command("")
    parse_options(top.get("Options", []), glob_cmd)
    commands = {}
    for line in top.get("Subcommands", []):
        m = re.match(r"^  (\S.*?)(?:\s{2,}\S.*)?$", line)
        if not m:
            continue
        names = [n.strip() for n in m.group(1).split(",")]
        cmd = Command(names[0])
        cmd.aliases = names[1:]
        sub = sections(help_text(vsclab, names[0]))
        parse_options(sub.get("Options", []), cmd)
        parse_positionals(sub.get("Positionals", []), cmd)
        for n in names:
            commands[n] = cmd
    return glob_cmd, commands


# --------------------------------------------------------------------------------------------
# Command lines


def shell_commands(lines):
    """Joins continued lines and yields (line_no, text) per command segment."""
    pending, start = "", None
    for no, line in lines:
        if start is None:
            start = no
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
            continue
        full, pending, first = pending + line, "", start
        start = None
        yield first, full


def vsclab_invocations(text):
    """The argument lists of the vsclab commands in one shell line (None if it does not parse
    as shell words)."""
    text = re.sub(r"^\s*\$\s+", "", text)
    try:
        lexer = shlex.shlex(text, posix=True, punctuation_chars=";&|")
        lexer.whitespace_split = True
        lexer.commenters = "#"
        words = list(lexer)
    except ValueError:
        return None
    out, segment = [], []
    for w in words + [";"]:
        if w and set(w) <= set(";&|"):
            args = program_args(segment)
            if args is not None:
                out.append(args)
            segment = []
        else:
            segment.append(w)
    return out


def program_args(words):
    i = 0
    while i < len(words) and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*=.*", words[i]):
        i += 1
    while i < len(words) and words[i] in ("do", "then", "else", "time"):
        i += 1
    if i < len(words) and os.path.basename(words[i]) in ("mpirun", "mpiexec"):
        j = i + 1
        while j < len(words) and os.path.basename(words[j]) != "vsclab":
            j += 1
        i = j
    if i < len(words) and (words[i] == "vsclab" or words[i].endswith("/vsclab")):
        # A synopsis (`vsclab run <study.toml> [--out DIR] [--set KEY=VALUE]...`): its brackets
        # and ellipses are not part of the words.
        args = (re.sub(r"^\[+|\]+$", "", w[:-3] if w.endswith("...") else w)
                for w in words[i + 1:])
        return [w for w in args if w]
    return None


def placeholder(word):
    """A word that stands for a value in a synopsis: `STUDY`, `KIND`, `<study.toml>`."""
    return re.fullmatch(r"[A-Z][A-Z0-9_]+(\.[a-z]+)?|<[^>]*>", word) is not None


def check_command(tree, glob_cmd, commands, args, where, problems, whole=True):
    """`whole`: a command line of a code block, which must be complete; an inline span may name
    a subcommand or an option alone (`vsclab describe`, `vsclab --plugin FILE`)."""
    sub, positionals, helped = None, [], not whole
    problems.seen(*where, "command `vsclab " + " ".join(args) + "`")
    i = 0
    while i < len(args):
        w = args[i]
        if w.startswith("-") and len(w) > 1 and not re.fullmatch(r"-[0-9.].*", w):
            name, eq, _ = w.partition("=")
            owners = ([sub] if sub else []) + [glob_cmd]
            opt = next((o for o in (c.option(name) for c in owners) if o), None)
            if opt is None and not name.startswith("--") and len(name) > 2:
                opt = next((o for o in (c.option(name[:2]) for c in owners) if o), None)
                if opt is not None and opt.takes_value:
                    eq = "="  # -j2: the value attached
                else:
                    opt = None
            if opt is None:
                owner = f"`vsclab {sub.name}`" if sub else "`vsclab`"
                problems.add(*where, f"`{w}` is not an option of {owner}")
            else:
                helped = helped or name in ("-h", "--help", "--version")
                if opt.takes_value and not eq:
                    i += 1
                    if i >= len(args):
                        problems.add(*where, f"`{name}` needs a value")
        elif sub is None:
            if placeholder(w):
                return  # `vsclab SUBCOMMAND ...`: nothing more to check
            if w not in commands:
                problems.add(*where, f"`{w}` is not a subcommand of vsclab "
                                     f"(vsclab --help lists {', '.join(sorted(commands))})")
                return
            sub = commands[w]
        else:
            positionals.append(w)
        i += 1
    if sub is None:
        if not helped:
            problems.add(*where, "no subcommand")
        return
    if len(positionals) > len(sub.positionals):
        problems.add(*where, f"`vsclab {sub.name}` takes {len(sub.positionals)} positional "
                             f"argument(s), given {len(positionals)}: {' '.join(positionals)}")
    for spec, value in zip(sub.positionals, positionals):
        if spec["choices"] and value not in spec["choices"] and not placeholder(value):
            problems.add(*where, f"`{value}` is not one of `vsclab {sub.name}`'s "
                                 f"{spec['name']}: {', '.join(spec['choices'])}")
        first = value.split("/", 1)[0]
        if "/" in value and first in tree.top and not tree.exists(value):
            problems.add(*where, f"`{value}`: no such file in the repository")
    missing = [s["name"] for s in sub.positionals[len(positionals):] if s["required"]]
    if missing and not helped:
        problems.add(*where, f"`vsclab {sub.name}` needs {', '.join(missing)}")


# --------------------------------------------------------------------------------------------
# The CLI reference


def check_reference(tree, glob_cmd, commands, problems):
    page = "docs/cli.md"
    path = tree.real(page)
    if not os.path.isfile(path):
        problems.add("docs/cli.md", 1, "the CLI reference is missing")
        return
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    heads = [(i, l) for i, l in enumerate(lines) if l.startswith("## ")]
    bounds = {}
    for k, (i, l) in enumerate(heads):
        end = heads[k + 1][0] if k + 1 < len(heads) else len(lines)
        bounds[i] = (l, "\n".join(lines[i:end]))

    def section(pred):
        for i, (head, body) in bounds.items():
            if pred(head):
                return i + 1, body
        return None, None

    def named(body, word):
        return re.search(r"(?<![\w-])" + re.escape(word) + r"(?![\w-])", body) is not None

    line, body = section(lambda h: "global options" in h.lower())
    if body is None:
        problems.add(page, 1, "no `## Global options` section")
    else:
        for o in glob_cmd.options:
            for n in o.names:
                if not named(body, n):
                    problems.add(page, line, f"global option `{n}` (vsclab --help) is not named")
    for cmd in {id(c): c for c in commands.values()}.values():
        line, body = section(lambda h: re.search(r"`vsclab " + re.escape(cmd.name) + r"`", h))
        if body is None:
            problems.add(page, 1, f"no `## ` section titled with `vsclab {cmd.name}`")
            continue
        words = cmd.aliases + [p["name"] for p in cmd.positionals]
        words += [n for o in cmd.options for n in o.names if n not in ("-h", "--help")]
        for w in words:
            if not named(body, w):
                problems.add(page, line, f"`{w}` of `vsclab {cmd.name}` (its --help) is not named "
                                         "in its section")


# --------------------------------------------------------------------------------------------


# --------------------------------------------------------------------------------------------
# The study-file keys: the loader's lists against docs/study-files.md

# (source file, the check_keys context, what the page must do with the keys): the top-level
# keys are listed in the page's "Allowed top-level keys:" paragraph, the [[sweep]] keys each in
# the first cell of a row of the key table of its "## Sweeps" section.
STUDY_KEY_LISTS = [
    ("studies/src/study/study_file.cpp", "study file", "top-level"),
    ("studies/src/sweeps/sweep_config.cpp", "[[sweep]]", "sweep"),
]


def loader_keys(tree, source, context):
    """The keys of the loader's check_keys(..., "<context>", {"a", "b", ...}) call in `source`,
    or None if the call is not found."""
    with open(tree.real(source), encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"check_keys\([^;]*?\"" + re.escape(context) + r"\",\s*\{([^}]*)\}", text)
    return re.findall(r"\"([^\"]+)\"", m.group(1)) if m else None


def paragraph_after(lines, start):
    """The lines from `start` up to the next blank line."""
    end = start
    while end < len(lines) and lines[end].strip():
        end += 1
    return "\n".join(lines[start:end])


def section_table_keys(lines, heading):
    """The first cells' code spans of the first table of the section `heading` (its line, or
    None), as a set."""
    try:
        i = next(k for k, l in enumerate(lines) if l.strip() == heading)
    except StopIteration:
        return None, None
    keys, in_table = set(), False
    for k in range(i + 1, len(lines)):
        l = lines[k]
        if l.startswith("#"):
            break
        if l.startswith("|"):
            in_table = True
            keys |= set(code_spans(l.split("|")[1]))
        elif in_table:
            break
    return i + 1, keys


def check_study_keys(tree, problems):
    page = "docs/study-files.md"
    with open(tree.real(page), encoding="utf-8") as f:
        lines = f.read().split("\n")
    for source, context, what in STUDY_KEY_LISTS:
        keys = loader_keys(tree, source, context)
        if keys is None:
            problems.add(source, 1, f"no check_keys(..., \"{context}\", {{...}}) call found")
            continue
        if what == "top-level":
            start = next((k for k, l in enumerate(lines) if "Allowed top-level keys:" in l), None)
            if start is None:
                problems.add(page, 1, "no \"Allowed top-level keys:\" paragraph")
                continue
            listing = paragraph_after(lines, start).split("Allowed top-level keys:", 1)[1]
            listing = listing.split("Any other key", 1)[0]
            line, documented = start + 1, set(code_spans(listing))
            where = "its list of allowed top-level keys"
        else:
            line, documented = section_table_keys(lines, "## Sweeps")
            if documented is None:
                problems.add(page, 1, "no `## Sweeps` section")
                continue
            where = "the [[sweep]] key table"
        for k in keys:
            if k not in documented:
                problems.add(page, line, f"`{k}`, a {what} key the loader accepts ({source}), is "
                                         f"missing from {where}")
        if what == "top-level":
            for k in sorted(documented - set(keys)):
                problems.add(page, line, f"`{k}` is listed as a top-level key, but the loader "
                                         f"({source}) refuses it")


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
