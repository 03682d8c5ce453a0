"""Ctrl-C between units of work: recorded in the block, raised at ``check()``, raised at
once the second time, and the handler given back after the block."""

from __future__ import annotations

import os
import signal
import threading

import pytest

from fuzzyacc.interrupt import between_units


def _press() -> None:
    os.kill(os.getpid(), signal.SIGINT)


def test_the_first_ctrl_c_waits_for_the_check():
    units = []
    with pytest.raises(KeyboardInterrupt), between_units() as check:
        for k in range(3):
            check()
            units.append(k)
            if k == 1:
                _press()  # the unit in hand goes on to its end
    assert units == [0, 1]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_a_second_ctrl_c_stops_at_once():
    reached = False
    with pytest.raises(KeyboardInterrupt), between_units():
        _press()
        _press()
        reached = True
    assert not reached
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_without_a_ctrl_c_nothing_is_raised_and_the_handler_comes_back():
    with between_units() as check:
        check()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_application_handler_and_other_threads_are_left_alone():
    seen = []
    previous = signal.signal(signal.SIGINT, lambda *_: seen.append(1))
    try:
        with between_units() as check:
            _press()
            check()  # the application's handler ran, not ours
        assert seen == [1] and signal.getsignal(signal.SIGINT) is not signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, previous)
    checks = []

    def in_thread():
        with between_units() as check:
            checks.append(check)

    worker = threading.Thread(target=in_thread)
    worker.start()
    worker.join()
    assert checks and signal.getsignal(signal.SIGINT) is signal.default_int_handler
