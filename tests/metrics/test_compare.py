"""The fuzzy-vs-fixed-PID verdict on made-up scores: what counts as a win."""

import pytest

from fuzzyacc.metrics.compare import wins


def scores(settling, overshoot, peak):
    return {"settling_time_s": settling, "overshoot": overshoot, "peak_accel": peak}


@pytest.mark.parametrize(
    ("fuzzy", "pid", "expected"),
    [
        (scores(9.0, 1.0, 1.0), scores(10.0, 1.0, 1.0), True),  # sooner
        (scores(11.0, 0.5, 1.0), scores(10.0, 1.0, 1.0), True),  # less overshoot
        (scores(11.0, 1.5, 1.0), scores(10.0, 1.0, 1.0), False),  # later and more
        (scores(9.0, 0.5, 1.1), scores(10.0, 1.0, 1.0), False),  # but brakes harder
        (scores(None, 0.0, 0.5), scores(10.0, 1.0, 1.0), False),  # never settles
        (scores(float("nan"), 0.0, 0.5), scores(10.0, 1.0, 1.0), False),
        (scores(30.0, 2.0, 1.0), scores(None, 1.0, 1.0), True),  # the PID never settles
        (scores(None, 0.5, 1.0), scores(None, 1.0, 1.0), True),  # neither: overshoot decides
    ],
)
def test_verdict(fuzzy, pid, expected):
    assert wins(fuzzy, pid) is expected
