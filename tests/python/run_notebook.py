#!/usr/bin/env python3
"""Executes a notebook with nbclient (a fresh kernel of this interpreter) and fails on the first
cell that raises; nothing is written back.

    run_notebook.py NOTEBOOK.ipynb
"""
import os
import sys
import time

import nbformat
from nbclient import NotebookClient


def main():
    path = sys.argv[1]
    nb = nbformat.read(path, as_version=4)
    t0 = time.monotonic()
    # The kernel runs in the notebook's folder; the package comes from PYTHONPATH (ctest sets it).
    NotebookClient(nb, timeout=240, kernel_name="python3",
                   resources={"metadata": {"path": os.path.dirname(os.path.abspath(path))}}).execute()
    cells = sum(1 for c in nb.cells if c.cell_type == "code")
    print(f"{path}: {cells} code cells executed in {time.monotonic() - t0:.1f} s")


if __name__ == "__main__":
    main()
