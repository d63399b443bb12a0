"""The study-file keys: the loader's lists against docs/study-files.md.

Part of check_docs.py (its docstring describes the checks)."""
import re

from .markdown import code_spans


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
