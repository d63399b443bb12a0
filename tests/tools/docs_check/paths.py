"""Check 1: the repository paths of code spans and links, their line numbers and anchors.

Part of check_docs.py (its docstring describes the checks)."""
import glob
import os
import re

from .markdown import split_blocks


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

PATH_WORD = re.compile(r"(?P<path>[A-Za-z0-9_.+\-/*]+?)(?::(?P<l1>\d+)(?:-(?P<l2>\d+))?)?")
EXTENSION = re.compile(r"\.[A-Za-z][A-Za-z0-9]{0,5}$")
LINK_LINES = re.compile(r"L(\d+)(?:-L?(\d+))?")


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
