"""Where numba caches fuzzyacc's compiled kernels.

numba keys a cached function on its own file only, not on the files of the functions it
calls, so a kernel calling into another module could load stale machine code after that
module changed. The cache therefore lives in a folder named after a hash of the whole
package's source: any change to any source file starts a fresh cache.
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from pathlib import Path

import numba


def _source_hash() -> str:
    digest = hashlib.sha256()
    root = Path(__file__).resolve().parent
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


def _cache_dir() -> Path:
    base = os.environ.get("NUMBA_CACHE_DIR") or os.environ.get("XDG_CACHE_HOME")
    base = Path(base) if base else Path.home() / ".cache"
    return base / "fuzzyacc-numba" / _source_hash()


def configure() -> None:
    target = _cache_dir()
    try:
        target.mkdir(parents=True, exist_ok=True)
    except OSError:
        target = Path(tempfile.gettempdir()) / "fuzzyacc-numba" / _source_hash()
        target.mkdir(parents=True, exist_ok=True)
    numba.config.CACHE_DIR = str(target)


configure()
