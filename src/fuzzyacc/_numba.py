"""Where numba caches fuzzyacc's compiled kernels.

numba keys a cached function on its own file only, not on the files of the functions it
calls or of the globals it reads (frozen into the machine code), so a kernel calling into
another module could load stale machine code after that module changed. The cache
therefore lives in a folder named after a hash of the source of every module that
compiles a kernel (``njit`` and its kin) and of every package module those import,
directly or not: a change to any of them starts a fresh cache, while a change to the
rest (the controllers' Python side, the scenarios, the command line, the metrics, the
reports, which hand kernels arrays at run time and are no part of their machine code)
keeps the compiled kernels.

The folder is fuzzyacc's alone: a cache locator of its own claims the package's source
files and no others, so numba's settings are left as they were and another library's
kernels (or the user's) cache where numba would put them.
"""

from __future__ import annotations

import hashlib
import os
import re
import stat
import tempfile
from pathlib import Path

from numba.core import caching, event

_RELATIVE = re.compile(r"^\s*from (\.+)([\w.]*) import (.+)$", re.M)
#: a module that compiles kernels: it calls numba's decorators through the module (as
#: ``numba`` or ``nb``, then ``njit``, ``jit`` and their kin) or imports them by name, or
#: imports the package's own (:mod:`._numeric`'s ``jit``, ``kernel``, ``inline``). This
#: module's text matches none of these: it compiles nothing, and editing it keeps the
#: kernels' cache
_KERNEL = re.compile(
    r"\b(?:nb|numba)\.(?:njit|jit|vectorize|guvectorize|cfunc|stencil)\b"
    r"|^\s*from numba import .*\b(?:njit|jit|vectorize|cfunc)\b"
    r"|^\s*from \.+_numeric import (?:\([^)]*|[^\n]*)\b(?:jit|kernel|inline)\b",
    re.M,
)


def _imports(path: Path, root: Path) -> set[Path]:
    """The package's modules that ``path`` imports relatively (``from .x import y``,
    ``from .. import z``: a name may be a module too, and then only that module counts)."""
    out = set()
    text = path.read_text(encoding="utf-8")
    for dots, module, names in _RELATIVE.findall(text):
        base = path.parent
        for _ in range(len(dots) - 1):
            base = base.parent
        target = base.joinpath(*module.split(".")) if module else base
        names = names.strip("() \\").replace("\n", " ")
        modules = [target / f"{n.strip().split(' ')[0]}.py" for n in names.split(",")]
        # a name that is a module binds that module; any other comes from the module
        # itself (or the package's __init__)
        candidates = [m for m in modules if m.is_file()]
        if len(candidates) < len(modules):
            candidates += [target.with_suffix(".py"), target / "__init__.py"]
        out |= {c.resolve() for c in candidates if c.is_file() and root in c.resolve().parents}
    return out


def kernel_sources(root: Path) -> list[Path]:
    """The modules that compile kernels and all package modules they import."""
    todo = [p.resolve() for p in root.rglob("*.py") if _KERNEL.search(p.read_text("utf-8"))]
    seen: set[Path] = set()
    while todo:
        path = todo.pop()
        if path not in seen:
            seen.add(path)
            todo.extend(_imports(path, root.resolve()) - seen)
    return sorted(seen)


def _source_hash(root: Path | None = None) -> str:
    root = (root or Path(__file__).parent).resolve()
    digest = hashlib.sha256()
    for path in kernel_sources(root):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _cache_dir() -> Path:
    base = os.environ.get("NUMBA_CACHE_DIR") or os.environ.get("XDG_CACHE_HOME")
    base = Path(base) if base else Path.home() / ".cache"
    return base / "fuzzyacc-numba" / _source_hash()


def _private(folder: Path) -> bool:
    """Whether ``folder`` is a real folder of this user's that no one else may write (an
    index numba unpickles must be ours alone)."""
    try:
        info = folder.lstat()
    except OSError:
        return False
    owner = not hasattr(os, "getuid") or info.st_uid == os.getuid()
    return stat.S_ISDIR(info.st_mode) and owner and not info.st_mode & 0o022


def _fallback() -> Path:
    """A cache of this user's own in the temporary folder (created 0700 and checked: a
    shared temporary folder may hold one planted by another user), else a fresh private
    one for this process alone."""
    user = os.getuid() if hasattr(os, "getuid") else os.getlogin()
    folder = Path(tempfile.gettempdir()) / f"fuzzyacc-numba-{user}"
    try:
        folder.mkdir(mode=0o700, exist_ok=True)
    except OSError:
        pass
    if _private(folder):
        target = folder / _source_hash()
        try:
            target.mkdir(mode=0o700, exist_ok=True)
            if _private(target):
                return target
        except OSError:
            pass
    return Path(tempfile.mkdtemp(prefix="fuzzyacc-numba-"))


_ROOT = Path(__file__).parent.resolve()
# numba's older releases name these with a leading underscore
_PROVIDED = getattr(caching, "UserProvidedCacheLocator", None) or caching._UserProvidedCacheLocator
_IMPL = getattr(caching, "CacheImpl", None) or caching._CacheImpl
_FOLDER: str | None = None  # where this process caches the package's kernels


def cache_folder() -> str:
    """The folder this process caches fuzzyacc's kernels in."""
    return _FOLDER or str(_cache_dir())


class KernelCacheLocator(_PROVIDED):
    """numba's locator of a cache folder given by the user, for the package's own
    source files only and pointing at :func:`cache_folder`; for any other file it
    declines, and numba's own locators follow."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = os.path.join(cache_folder(), self.get_suitable_cache_subpath(py_file))

    @classmethod
    def from_function(cls, py_func, py_file):
        if _ROOT not in Path(py_file).resolve().parents:
            return None
        # the source-file locators' check (the file exists, the folder is writable)
        return super(_PROVIDED, cls).from_function(py_func, py_file)


def configure() -> None:
    """Choose the kernels' cache folder and put the package's locator first among
    numba's (where ``NUMBA_CACHE_LOCATOR_CLASSES`` names the locators instead, numba
    uses those)."""
    global _FOLDER
    target = _cache_dir()
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError:  # no home cache: never a folder others can write
        target = _fallback()
    _FOLDER = str(target)
    locators = _IMPL._locator_classes
    if KernelCacheLocator not in locators:
        locators.insert(0, KernelCacheLocator)


class CompileNotice(event.Listener):
    """A listener of numba's compile events that says once, on ``stream`` (standard
    error when None, as it is at the time), that kernels are being compiled and where
    their machine code is cached. A notice never fails a compile."""

    def __init__(self, stream=None):
        self.stream = stream
        self.said = False

    def on_start(self, _event) -> None:
        if self.said:
            return
        self.said = True
        import sys

        try:
            print(f"fuzzyacc: compiling the simulation kernels once (a few minutes on a "
                  f"fresh install or after an update; `fuzzyacc warmup` does it ahead), "
                  f"cached in {cache_folder()}", file=self.stream or sys.stderr,
                  flush=True)  # fmt: skip
        except (OSError, ValueError):  # a closed or broken stream
            pass

    def on_end(self, _event) -> None:
        pass


_NOTICE: CompileNotice | None = None


def announce_compiling() -> None:
    """Say once per process, on standard error, when numba first compiles a kernel (none
    was in the cache)."""
    global _NOTICE
    if _NOTICE is None:
        _NOTICE = CompileNotice()
        event.register("numba:compile", _NOTICE)


configure()
