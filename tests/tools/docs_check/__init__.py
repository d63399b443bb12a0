"""The parts of check_docs.py (README.md and docs/*.md against the tree and the CLI)."""
