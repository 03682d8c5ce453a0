"""The approach planner: its deceleration against closed forms, and what it does on
the gentle-stop and far-stop families (examples/families/)."""

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from fuzzyacc.control import _kernels as K
from fuzzyacc.control.registry import make_controller
from fuzzyacc.control.settings import load_settings, shipped_settings
from fuzzyacc.metrics.stops import family_table

FAMILIES = Path(__file__).parents[2] / "examples" / "families"
#: ISO 15622's limit: what an ACC may command (m/s²)
AUTHORITY = 3.5


def test_a_need_within_the_soft_deceleration_is_the_constant_one():
    assert K.planned_decel(10.0, 4.0, 50.0, 4.17, 0.8) == pytest.approx(36.0 / 100.0)
    assert K.planned_decel(3.0, 0.0, 9.0, 4.17, 0.8) == pytest.approx(0.5)
    assert K.planned_decel(3.0, 5.0, 9.0, 4.17, 0.8) == 0.0  # not faster: no need
    assert K.planned_decel(3.0, 0.0, 0.0, 4.17, 0.8) == math.inf  # no room


@pytest.mark.parametrize("v, room", [(27.8, 140.0), (12.0, 40.0), (20.0, 70.0)])
def test_the_soft_stop_profile_stops_in_the_room_it_was_given(v, room):
    """Braking as the planner says at every speed (a1 down to 15 km/h, then easing off
    linearly to the soft deceleration at rest) covers exactly ``room``."""
    soft_speed, soft = 4.17, 0.8
    a1 = K.planned_decel(v, 0.0, room, soft_speed, soft)
    assert a1 > v * v / (2 * room)  # the soft end costs the rest some deceleration

    def decel(u):
        return a1 if u >= soft_speed else soft + (a1 - soft) * u / soft_speed

    def rhs(_, y):
        return [-decel(max(y[0], 0.0)), max(y[0], 0.0)]

    stop = lambda _, y: y[0] - 1e-9  # noqa: E731
    stop.terminal = True
    run = solve_ivp(rhs, (0.0, 100.0), [v, 0.0], events=stop, max_step=0.01, rtol=1e-9)
    assert run.y[1, -1] == pytest.approx(room, rel=1e-4)
    # and recomputed on the way, the plan says the same deceleration (it is a plan)
    k = np.searchsorted(-run.y[0], -0.5 * (v + soft_speed))
    again = K.planned_decel(run.y[0, k], 0.0, room - run.y[1, k], soft_speed, soft)
    assert again == pytest.approx(a1, rel=2e-3)


def _planner(time_gap):
    """The shipped ACC's policy rows and settings vector (R, G), one car."""
    acc = make_controller("fuzzy-pid", 30.0, 0.02, "iso15622", "constant-time-gap", time_gap)
    return acc.R, acc.G


def test_a_near_plan_does_not_hide_an_approach_from_afar():
    """At a 1 s time gap behind a lead braking at 1.6 m/s² from 57 km/h: the stop behind
    it, 96 m ahead, is an approach from afar; the lead-speed plan, 1 m from its end, is
    following. The planner takes over for the stop (it used to see the nearer, harder
    plan and stay out, and the car then stopped on the floor's constant braking)."""
    R, G = _planner(1.0)
    v, lead, lead_acc, rng = 17.76, 15.85, -1.616, 20.79
    end = R[0, K.R_D0] + G[K.G_PLAN_MARGIN]
    stop = K.planned_decel(v, 0.0, rng - end + lead**2 / (2 * 1.616), G[K.G_PLAN_VSOFT],
                           G[K.G_PLAN_ASOFT])  # fmt: skip
    waiting = K.approach_plan(R, G, 0, rng, v, lead, lead_acc, False)
    assert waiting == pytest.approx(stop) and waiting >= G[K.G_PLAN_ON]
    # once planning, both plans count and the harder wins
    near = K.planned_decel(v, lead, rng - end - lead, G[K.G_PLAN_VSOFT], G[K.G_PLAN_ASOFT])
    assert near > stop
    assert K.approach_plan(R, G, 0, rng, v, lead, lead_acc, True) == pytest.approx(near)


def test_behind_a_braking_lead_the_speed_plan_needs_at_most_its_braking_and_a_margin():
    """Just past the time gap behind a lead braking gently, the lead-speed plan's end
    (the time gap at the lead's speed) recedes faster than the host closes, and its
    room comes back from zero, where u² / (2 room) has no bound: that was the jolt that
    ended two gentle stops at 2.6-2.7 m/s³. Behind a braking lead the plan needs at
    most the lead's braking plus ``approach.braking_margin``; behind a lead holding its
    speed the plan is what it was."""
    R, G = _planner(1.0)
    v, lead, room = 20.0, 19.0, 0.05
    rng = R[0, K.R_D0] + G[K.G_PLAN_MARGIN] + R[0, K.R_H] * lead + room
    free = K.planned_decel(v, lead, room, G[K.G_PLAN_VSOFT], G[K.G_PLAN_ASOFT])
    assert free == pytest.approx(1.0 / (2 * room))  # 10 m/s²
    braking = K.approach_plan(R, G, 0, rng, v, lead, -0.7, True)
    assert braking == pytest.approx(0.7 + G[K.G_PLAN_BRAKE_MARGIN])
    assert K.approach_plan(R, G, 0, rng, v, lead, 0.0, True) == pytest.approx(free)


@pytest.fixture(scope="module")
def gentle():
    return family_table(FAMILIES / "gentle-stops.yaml")


@pytest.fixture(scope="module")
def far():
    return family_table(FAMILIES / "far-stops.yaml")


def test_gentle_stops_brake_no_harder_than_the_lead_and_stop_behind_it(gentle):
    assert len(gentle) >= 20 and not gentle.collision.any()
    assert (gentle.peak_decel_2s <= gentle.lead_peak_decel_2s + 0.5).all(), gentle.peak_decel_2s
    assert (gentle.low_speed_decel <= 2.0).all(), gentle.low_speed_decel
    assert (gentle.low_speed_jerk <= 2.5).all(), gentle.low_speed_jerk
    # stopped 2-5 m behind the lead: the standstill gap (3 m) plus the plan's margin
    assert gentle.stopped_gap_m.between(2.0, 5.0).all(), gentle.stopped_gap_m


def test_far_stops_within_authority_brake_about_as_the_scenario_needs(far):
    within = far[far.first_seen_need <= AUTHORITY]
    assert len(within) >= 12 and not within.collision.any()
    allowed = 1.25 * within.first_seen_need + 0.3
    assert (within.peak_decel_2s <= allowed).all(), (within.peak_decel_2s - allowed).max()
    # grades of both signs among them
    grade = within["scenario.road.grade_pct"]
    assert grade.min() < -4 and grade.max() > 4


def test_the_papers_structure_ends_gentle_stops_hard():
    """The mechanism the shipped controller removes: the paper's PID (its derivative on
    the error) and the floor match the lead's deceleration but keep the closing speed,
    and brake hard in the last seconds (the shipped controller: none, above)."""
    paper = load_settings("paper")
    assert not paper.approach.enabled and shipped_settings().approach.enabled
    before = family_table(FAMILIES / "gentle-stops.yaml", settings=paper)
    assert (before.low_speed_decel > 2.0).sum() >= 3, before.low_speed_decel


@pytest.mark.parametrize("name", ["cut-ins", "brake-and-go", "stop-and-go"])
def test_cut_ins_brake_and_go_and_queues_keep_iso_15622_without_a_collision(name):
    """Close cut-ins (slower and faster, 10-50 m), leads that brake and go again, and
    stop-and-go queues (ISO profile): no collision within authority (the need from the
    moment the vehicle is seen at most 3.5 m/s²), every ISO 15622 check passed."""
    table = family_table(FAMILIES / f"{name}.yaml")
    within = table[table.first_seen_need <= AUTHORITY]
    assert len(within) >= 20 and not within.collision.any()
    for check in ("iso_decel_ok", "iso_accel_ok", "iso_jerk_ok"):
        assert table[check].astype(bool).all(), (check, table.loc[~table[check].astype(bool)])
    if name == "stop-and-go":  # each stop ends 2-5 m behind the lead
        assert table.stopped_gap_m.between(2.0, 5.0).all(), table.stopped_gap_m
