"""Ctrl-C between units of work, so that a long run stops where it can resume.

An interrupt raised wherever the main thread happens to be can be lost or changed: C
code in numpy, pandas and numba clears the errors of the Python it calls back (and an
interrupt raised there with them: the run goes on as if Ctrl-C had not been pressed),
or reports them as another error. Inside :func:`between_units` the first Ctrl-C only
records the request; the loop calls ``check()`` between units (a sweep's batch, a
tune's generation), which raises :class:`KeyboardInterrupt` there, once the unit before
is saved. A second Ctrl-C raises at once, as Python's own handler does.
"""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

_STOPPING = (b"fuzzyacc: stopping once the work in hand is saved (Ctrl-C again to stop "
             b"at once)\n")  # fmt: skip


def _never() -> None:
    pass


@contextmanager
def between_units() -> Iterator[Callable[[], None]]:
    """A ``check()`` to call between units of work: it raises KeyboardInterrupt once
    Ctrl-C has been pressed in the block. Where the process does not run Python's own
    SIGINT handler (another thread, an application's handler, an ignored signal), the
    block leaves the signal alone and ``check`` does nothing."""
    if (threading.current_thread() is not threading.main_thread()
            or signal.getsignal(signal.SIGINT) is not signal.default_int_handler):  # fmt: skip
        yield _never
        return
    pressed = False

    def handler(signum, frame) -> None:
        nonlocal pressed
        if pressed:
            raise KeyboardInterrupt
        pressed = True
        try:
            os.write(2, _STOPPING)  # unbuffered: no reentrant write into sys.stderr
        except OSError:
            pass

    def check() -> None:
        if pressed:
            raise KeyboardInterrupt

    signal.signal(signal.SIGINT, handler)
    try:
        yield check
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)
