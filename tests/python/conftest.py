"""Fixtures of the vsclab Python tests: the source tree, the CLI, and one run of the paper study
by the CLI and by the module, shared by the whole session (it is the longest study they run)."""

import os
import subprocess

import pytest

import vsclab

ROOT = os.environ.get("VSCLAB_SOURCE_DIR",
                      os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
CLI = os.environ.get("VSCLAB_CLI", os.path.join(ROOT, "build", "studies", "vsclab"))


def cli(*args, cwd=ROOT):
    """Runs the vsclab program; returns the completed process (check=True)."""
    return subprocess.run([CLI, *args], cwd=cwd, check=True, capture_output=True, text=True)


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def paper_cli(tmp_path_factory):
    """The paper study run by `vsclab run` (no figures): its output folder."""
    out = tmp_path_factory.mktemp("paper_cli")
    cli("run", "studies/paper.toml", "--out", str(out), "--no-plots", "-q", "-j", "2")
    return out


@pytest.fixture(scope="session")
def paper_py():
    """The paper study run by the module, as docs/python.md's quick start does."""
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        return vsclab.Study.load("studies/paper.toml").run(jobs=2)
    finally:
        os.chdir(cwd)
