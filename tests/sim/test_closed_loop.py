"""The closed loop runs the paper's four tests; basic safety and set-speed properties.

The comparison with the paper's reported figures is not asserted yet: the controllers'
gains are still being tuned (docs/control.md).
"""

import numpy as np
import pytest

from fuzzyacc.scenario.paper import PAPER
from fuzzyacc.sim.closed_loop import simulate


@pytest.fixture(scope="module")
def paper_runs():
    return simulate(PAPER.values())


def test_all_four_run_with_the_documented_columns(paper_runs):
    assert list(paper_runs.scenario.unique()) == list(PAPER)
    assert {"t", "speed", "acceleration", "a_des", "gap", "d_safe", "mode"} <= set(paper_runs)


def test_no_collision_and_set_speed_kept(paper_runs):
    for name, run in paper_runs.groupby("scenario"):
        assert np.nanmin(run.gap.to_numpy(), initial=np.inf) > 0, name
        v, v_set = run.speed.to_numpy(), PAPER[name].set_speed
        reached = np.nonzero(np.abs(v - v_set) < 1 / 3.6)[0]
        if reached.size:  # once at the set speed, never more than 1 km/h above it
            assert v[reached[0] :].max() <= v_set + 1 / 3.6, name


def test_modes(paper_runs):
    cc = paper_runs[paper_runs.scenario == "paper-cc-accel"]
    assert set(cc["mode"]) == {"CC"}
    cut = paper_runs[paper_runs.scenario == "paper-fc-cutin"]
    assert set(cut[cut.t < 5.0]["mode"]) == {"CC"} and set(cut[cut.t > 5.1]["mode"]) == {"FC"}
    # behind the cut-in car the host slows down to open the gap
    assert cut.speed.min() < PAPER["paper-fc-cutin"].set_speed - 2.0 / 3.6  # 2 km/h


def test_acceleration_within_the_paper_profile(paper_runs):
    assert paper_runs.a_des.between(-3.0, 3.0).all()
