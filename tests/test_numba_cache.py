"""The kernels' cache folder follows the source of the modules that compile kernels and
of what they import, and nothing else."""

from __future__ import annotations

import importlib.util
import os
import shutil
import stat
from pathlib import Path

from fuzzyacc import _numba
from fuzzyacc._numba import _source_hash, kernel_sources


def _tree(root: Path) -> None:
    (root / "sub").mkdir(parents=True)
    (root / "__init__.py").write_text("")
    (root / "sub" / "__init__.py").write_text("from ..front import N\n")
    (root / "sub" / "_k.py").write_text(
        "import numba\nfrom ..consts import (\n    G,\n)\ng = numba.njit(lambda: G)\n"
    )
    # uses numba but compiles nothing: hands kernels arrays at run time
    (root / "front.py").write_text(
        "import numba\nfrom .sub import _k\nN = numba.config.NUMBA_NUM_THREADS\n"
    )
    (root / "consts.py").write_text("G = 9.81\nfrom .deep import X\n")
    (root / "deep.py").write_text("X = 1\n")
    (root / "cli.py").write_text("from .sub import _k\n")


def test_a_kernel_its_imports_and_theirs_count_the_rest_does_not(tmp_path):
    _tree(tmp_path)
    names = {p.relative_to(tmp_path.resolve()).as_posix() for p in kernel_sources(tmp_path)}
    assert names == {"sub/_k.py", "consts.py", "deep.py"}  # not sub/__init__.py, front.py
    before = _source_hash(tmp_path)
    (tmp_path / "cli.py").write_text("from .sub import _k  # changed\n")
    assert _source_hash(tmp_path) == before  # the command line is not a kernel's
    (tmp_path / "front.py").write_text("import numba\nN = 2\n")
    assert _source_hash(tmp_path) == before  # nor a module that only calls numba
    (tmp_path / "deep.py").write_text("X = 2\n")
    assert _source_hash(tmp_path) != before  # imported, at one remove, by a kernel


def test_a_module_compiling_with_the_packages_decorators_counts(tmp_path):
    """A module whose kernels are declared with ``_numeric``'s decorators compiles
    kernels, whatever its import looks like, and so do the modules it imports."""
    (tmp_path / "__init__.py").write_text("")
    (tmp_path / "_numeric.py").write_text("import numba as nb\nkernel = nb.njit()\n")
    (tmp_path / "_k.py").write_text("from ._numeric import (\n    kernel,\n)\nfrom .a import X\n")
    (tmp_path / "_m.py").write_text("from ._numeric import TINY, inline\n")
    (tmp_path / "a.py").write_text("X = 1\n")
    (tmp_path / "b.py").write_text("from ._numeric import TINY\n")  # a constant only
    names = {p.relative_to(tmp_path.resolve()).as_posix() for p in kernel_sources(tmp_path)}
    assert names == {"_numeric.py", "_k.py", "_m.py", "a.py"}


def test_the_package_kernels_are_covered():
    root = Path(__import__("fuzzyacc").__file__).parent.resolve()
    names = {p.relative_to(root).as_posix() for p in kernel_sources(root)}
    assert {"fuzzy/_kernels.py", "control/_kernels.py", "sim/_loop.py", "vehicle/_plant.py",
            "vehicle/_lower.py", "scenario/_kernels.py", "units.py"} <= names  # fmt: skip
    assert not {"cli.py", "runner.py", "report/html.py", "metrics/suite.py", "control/acc.py",
                "sim/closed_loop.py", "fuzzy/engine.py", "scenario/lead.py",
                "_numba.py"} & names  # fmt: skip


def test_a_process_says_once_that_it_compiles():
    import io

    import numba
    from numba.core import event

    from fuzzyacc._numba import CompileNotice

    said = io.StringIO()
    notice = CompileNotice(said)
    event.register("numba:compile", notice)
    try:
        assert said.getvalue() == ""
        numba.njit(lambda x: x + 1)(1)  # not cached: compiled here
        numba.njit(lambda x: x + 2)(1)
    finally:
        event.unregister("numba:compile", notice)
    text = said.getvalue()
    assert text.count("\n") == 1 and "compiling the simulation kernels once" in text
    assert _numba.cache_folder() in text


def test_without_a_home_cache_the_fallback_is_private(tmp_path, monkeypatch):
    """The index numba unpickles never sits where another user can write: a folder of
    ours, 0700, in the temporary folder; a planted one (open to all, or a symlink) is
    passed over for a fresh private folder."""
    monkeypatch.setattr(_numba.tempfile, "gettempdir", lambda: str(tmp_path))
    mine = _numba._fallback()
    assert mine.parent == tmp_path / f"fuzzyacc-numba-{os.getuid()}"
    assert stat.S_IMODE(mine.parent.stat().st_mode) == 0o700 and _numba._private(mine)
    shutil.rmtree(mine.parent)
    planted = tmp_path / f"fuzzyacc-numba-{os.getuid()}"
    planted.mkdir()
    planted.chmod(0o777)
    got = _numba._fallback()
    assert planted not in got.parents and _numba._private(got)
    planted.rmdir()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir(mode=0o700)
    planted.symlink_to(elsewhere)
    got = _numba._fallback()
    assert elsewhere not in got.parents and planted not in got.parents and _numba._private(got)


def test_the_cache_folder_is_the_packages_alone(tmp_path):
    """Importing fuzzyacc leaves numba's settings as numba read them: the package's
    kernels cache in its own folder, a kernel of the user's where numba puts it."""
    import numba

    from fuzzyacc.scenario import _road

    assert numba.config.CACHE_DIR == os.environ.get("NUMBA_CACHE_DIR", "")
    assert _road.plan_view._cache.cache_path.startswith(_numba.cache_folder())
    (tmp_path / "mine.py").write_text(
        "import numba\n@numba.njit(cache=True)\ndef f(x):\n    return x + 1\n"
    )
    spec = importlib.util.spec_from_file_location("mine", tmp_path / "mine.py")
    mine = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mine)
    assert mine.f(1) == 2
    assert not mine.f._cache.cache_path.startswith(_numba.cache_folder())
    assert list((tmp_path / "__pycache__").glob("mine.f-*.nbi"))  # numba's own place
