"""Checks 2 and 3: `vsclab` command lines against the CLI's --help, and docs/cli.md.

Part of check_docs.py (its docstring describes the checks)."""
import os
import re
import shlex
import subprocess
import sys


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
