"""Numerical helpers shared by the compiled kernels of every layer, and the one set of
jit decorators they are all compiled with."""

from __future__ import annotations

import sys

import numba as nb
from numba.core.compiler import Compiler

TINY = sys.float_info.min  # the smallest normal double, about 2.2e-308


def prange_only() -> dict:
    """numba's ``parallel`` options for a kernel whose only parallelism is its explicit
    ``prange``: no numpy expression, reduction or comprehension turned into a parallel
    loop, and no fusion of such loops. The kernels have none that would run in
    parallel (inside a prange they run serially anyway), and the passes looking for
    them took most of the closed loop's compile time (the fusion pass alone 94 of its
    287 s). A fresh dict each call: numba consumes it."""
    off = ("numpy", "reduction", "comprehension", "setitem", "inplace_binop", "stencil", "fusion")
    return {"prange": True} | dict.fromkeys(off, False)


#: the options every kernel of the package is compiled with: cached on disk (in
#: :mod:`._numba`'s folder), run without the GIL, and numpy's error model (a division
#: by zero gives inf or NaN, as numpy does, not an exception)
KERNEL_OPTIONS = {"cache": True, "nogil": True, "error_model": "numpy"}


def jit(**extra):
    """numba's ``njit`` with :data:`KERNEL_OPTIONS` and ``extra`` (the one place the
    package's kernels are declared: the loops' runtime and alias settings, parallel)."""
    return nb.njit(**KERNEL_OPTIONS, **extra)


#: a kernel called from Python or from other kernels
kernel = jit()
#: a kernel inlined into its callers at numba's level: no call boundary in the inner
#: loops, and no reference counted per array passed (a call would count one for each
#: of the plant's tables on every step)
inline = jit(inline="always")


@inline
def flushed(x):
    """``x``, or 0 where it is subnormal. A first-order lag or a fade decaying to 0 ends in
    subnormal numbers that stop decaying (the step rounds to no change) and stay, and
    every operation on one costs the processor some hundred cycles: a long run's cost
    per step doubled once its brakes had been off for 40 s. Values that never become
    subnormal are unchanged, so results are too."""
    return 0.0 if abs(x) < TINY else x


class NoAlias(Compiler):
    """numba's compiler, with every array argument declared not to alias another (the
    promise a ``prange`` body's kernel gets): stores into one array then do not force
    values read from another to be read again. Only for kernels whose arrays are each
    an array of its own (never two views of one)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.state.flags.noalias = True
