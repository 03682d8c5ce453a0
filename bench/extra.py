"""Print the requirements of one optional-dependency group of pyproject.toml.

Used by the Makefile to install the peers of the benchmarks (the ``bench`` extra) into
their own environment without installing fuzzyacc there.
"""

import sys
from pathlib import Path

import tomllib

with open(Path(__file__).resolve().parent.parent / "pyproject.toml", "rb") as f:
    extras = tomllib.load(f)["project"]["optional-dependencies"]
print(" ".join(r.replace(" ", "") for r in extras[sys.argv[1]]))
