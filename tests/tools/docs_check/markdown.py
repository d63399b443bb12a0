"""Reading the pages: the problems found, the markdown files, their blocks, code spans and links.

Part of check_docs.py (its docstring describes the checks)."""
import os
import re


LINK = re.compile(r"!?\[[^\]]*\]\(([^()\s]*)\)")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")


class Problems:
    def __init__(self, verbose=False):
        self.items, self.verbose = [], verbose

    def seen(self, file, line, what):
        if self.verbose:
            print(f"{file}:{line}: checked {what}")

    def add(self, file, line, message):
        self.items.append(f"{file}:{line}: {message}")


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
