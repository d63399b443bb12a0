#!/usr/bin/env python3
"""Writes pantograph.ipynb from pantograph.py: a cell per "# %%" block ("# %% [markdown]":
a markdown cell, its lines without "# "). Edit the script, then run this; a test checks that the
two agree.

    make_notebook.py [SCRIPT.py [NOTEBOOK.ipynb]]
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def cells_of(script_text):
    cells = []
    for block in script_text.split("# %%")[1:]:
        head, _, body = block.partition("\n")
        body = body.strip("\n")
        if head.strip() == "[markdown]":
            lines = [ln[2:] if ln.startswith("# ") else ln.lstrip("#") for ln in body.splitlines()]
            cells.append({"cell_type": "markdown", "metadata": {}, "source": "\n".join(lines)})
        else:
            cells.append({"cell_type": "code", "execution_count": None, "metadata": {},
                          "outputs": [], "source": body})
    for i, c in enumerate(cells):  # nbformat stores a source as a list of lines
        c["id"] = f"cell-{i}"
        c["source"] = [ln + "\n" for ln in c["source"].split("\n")]
        c["source"][-1] = c["source"][-1].rstrip("\n")
    return cells


def notebook_of(script_text):
    return {"cells": cells_of(script_text),
            "metadata": {"kernelspec": {"display_name": "Python 3", "language": "python",
                                        "name": "python3"},
                         "language_info": {"name": "python"}},
            "nbformat": 4, "nbformat_minor": 5}


def text_of(nb):
    return json.dumps(nb, indent=1, ensure_ascii=False) + "\n"


def main():
    script = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "pantograph.py")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.splitext(script)[0] + ".ipynb"
    with open(script) as f:
        nb = notebook_of(f.read())
    with open(out, "w") as f:
        f.write(text_of(nb))


if __name__ == "__main__":
    main()
