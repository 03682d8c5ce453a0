"""The loop stepped from Python is the whole-run kernel, step for step, whatever runs
in it; the peers run in it on our car."""

from __future__ import annotations

import numpy as np
import pytest

from fuzzyacc.control.registry import controller_spec, make_controller, names
from fuzzyacc.metrics.suite import run_suite
from fuzzyacc.scenario.library import resolve
from fuzzyacc.sim.closed_loop import run_arrays, simulate
from fuzzyacc.sim.platoon import platoon_ahead, platoon_rows
from fuzzyacc.sim.stepped import run_stepped


def _cases(spec):
    return [s for s, _ in resolve(spec)]


def test_fuzzy_pid_stepped_is_the_kernel_on_the_standard_suite():
    """Every recorded channel of all 33 scenarios, bit for bit (NaN where NaN)."""
    scenarios = _cases("standard")
    whole, _ = run_suite(scenarios, "iso15622")
    stepped, rows = run_suite(scenarios, "iso15622", "fuzzy-pid", timed=True)
    columns = [c for c in whole.columns if c not in ("scenario", "mode")]
    assert whole.shape[0] == stepped.shape[0] > 33 * 1000
    assert (whole["mode"] == stepped["mode"]).all()
    np.testing.assert_array_equal(whole[columns].to_numpy(float), stepped[columns].to_numpy(float))
    assert all(r["controller"] == "fuzzy-pid" and r["step_cost_us"] > 0 for r in rows)


def test_pid_and_a_platoon_stepped_are_the_kernel():
    scenarios = _cases("paper")
    _, rec = run_arrays(scenarios, profile="paper", controller="pid")
    _, rec2, extra, cost = run_stepped(scenarios, "pid")
    np.testing.assert_array_equal(rec, rec2)
    assert extra == {} and cost > 0
    head = scenarios[2]  # paper-fc-follow
    rows = platoon_rows(head, [(head.speed0, -1.0)] * 3)
    ahead = platoon_ahead([3])
    _, rec = run_arrays(rows, ahead=ahead)
    _, rec2, _, _ = run_stepped(rows, "fuzzy-pid", ahead=ahead)
    np.testing.assert_array_equal(rec, rec2)


@pytest.mark.parametrize("name", [c for c in names() if not controller_spec(c).compiled])
def test_each_peer_follows_a_lead_on_our_car_without_collision(name):
    """paper-fc-follow: the lead slows and speeds up again; every peer keeps a gap,
    stays within the paper profile's limits and records its desired gap."""
    (s,) = [c for c in _cases("paper") if c.name == "paper-fc-follow"]
    frame = simulate([s], profile="paper", controller=name)
    assert frame["gap"].min() > 5.0
    assert frame["a_des"].between(-3.0, 3.0).all()
    following = frame["mode"] == "FC"
    assert following.mean() > 0.9 and frame.loc[following, "d_safe"].notna().all()
    assert frame.attrs["step_cost_us"] > 0


def test_a_controller_object_and_an_unknown_name():
    (s,) = _cases("paper-cc-accel")
    law = make_controller("idm", [s.set_speed], 0.02, "paper")
    _, rec, _, _ = run_stepped([s], law)
    assert np.nanmax(rec[0, :, 0]) < s.set_speed + 0.3  # IDM approaches v0 from below
    with pytest.raises(ValueError, match="unknown controller 'acc2'"):
        make_controller("acc2", [30.0], 0.02)
