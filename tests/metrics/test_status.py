"""A scored run's status in words and its rank: collisions first, clean runs last."""

from __future__ import annotations

from fuzzyacc.metrics.status import marks, rank, severity, status

CLEAN = {"collision_s": None, "collision": False, "takeover_request_s": None,
         "iso_pass": True, "time_gap_below_s": 0.0, "safety_pass": True,
         "beyond_authority": False}  # fmt: skip


def test_each_mark_in_words():
    assert status(CLEAN) == "pass" and severity(CLEAN) == "pass" and marks(CLEAN) == []
    assert status({**CLEAN, "iso_pass": False}) == "ISO violation"
    assert status({**CLEAN, "time_gap_below_s": 1.2}) == "time gap under 0.8 s"
    hit = {**CLEAN, "collision_s": 9.3, "collision": True, "time_gap_below_s": 2.0,
           "safety_pass": False}  # fmt: skip
    assert status(hit) == "collision" and severity(hit) == "fail"  # the short gap implied


def test_beyond_authority_says_so_and_a_timely_takeover_is_no_failure():
    row = {**CLEAN, "beyond_authority": True, "collision_s": 14.1, "collision": True,
           "takeover_request_s": 10.1}  # fmt: skip
    assert status(row) == "collision, takeover request (beyond authority)"
    assert severity(row) == "warn"
    assert severity({**row, "safety_pass": False}) == "fail"


def test_worst_first():
    rows = [
        CLEAN,
        {**CLEAN, "time_gap_below_s": 0.5},
        {**CLEAN, "iso_pass": False},
        {**CLEAN, "takeover_request_s": 3.0},
        {**CLEAN, "collision_s": 1.0, "safety_pass": False},
    ]
    assert sorted(rows, key=rank) == rows[::-1]
