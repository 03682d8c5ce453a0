"""The kernels' cache folder follows the source of the kernels and of what they import,
and nothing else."""

from __future__ import annotations

from pathlib import Path

from fuzzyacc._numba import _source_hash, kernel_sources


def _tree(root: Path) -> None:
    (root / "sub").mkdir(parents=True)
    (root / "__init__.py").write_text("")
    (root / "sub" / "__init__.py").write_text("")
    (root / "sub" / "_k.py").write_text("import numba\nfrom ..consts import (\n    G,\n)\n")
    (root / "consts.py").write_text("G = 9.81\nfrom .deep import X\n")
    (root / "deep.py").write_text("X = 1\n")
    (root / "cli.py").write_text("from .sub import _k\n")


def test_a_kernel_its_imports_and_theirs_count_the_rest_does_not(tmp_path):
    _tree(tmp_path)
    names = {p.relative_to(tmp_path.resolve()).as_posix() for p in kernel_sources(tmp_path)}
    assert names == {"sub/_k.py", "consts.py", "deep.py"}
    before = _source_hash(tmp_path)
    (tmp_path / "cli.py").write_text("from .sub import _k  # changed\n")
    assert _source_hash(tmp_path) == before  # the command line is not a kernel's
    (tmp_path / "deep.py").write_text("X = 2\n")
    assert _source_hash(tmp_path) != before  # imported, at one remove, by a kernel


def test_the_package_kernels_are_covered():
    root = Path(__import__("fuzzyacc").__file__).parent.resolve()
    names = {p.relative_to(root).as_posix() for p in kernel_sources(root)}
    assert {"fuzzy/_kernels.py", "control/_kernels.py", "sim/_loop.py", "vehicle/_plant.py",
            "vehicle/_lower.py", "scenario/_kernels.py", "units.py"} <= names  # fmt: skip
    assert not {"cli.py", "runner.py", "report/html.py", "metrics/suite.py"} & names
