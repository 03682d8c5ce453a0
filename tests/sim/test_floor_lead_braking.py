"""The kinematic floor's stopping need behind a lead braking gently to a stop from high
speed: the case a sweep found (docs/control.md, the kinematic floor); closing fast on a
lead braking far from its stop, and slow behind a lead braking harder than the host may:
the cases the random scenarios of bench/fuzz.py found."""

import numpy as np
import pytest

from fuzzyacc.control.settings import merged, presets, settings_from_mapping, shipped_settings
from fuzzyacc.scenario.files import load_scenario_file
from fuzzyacc.sim.closed_loop import simulate
from fuzzyacc.validate import load_yaml

#: (lead braking m/s², lead km/h, host km/h): leads faster than the host at the start
#: that brake to a stop at 1.1-1.5 m/s², the host closing in at its 110 km/h set speed
CASES = [(1.41, 115.9, 55.8), (1.29, 127.9, 66.0), (1.25, 125.2, 69.1), (1.48, 120.0, 80.0)]


@pytest.fixture(scope="module")
def scenarios(tmp_path_factory):
    folder = tmp_path_factory.mktemp("floor")
    out = []
    for i, (rate, lead, host) in enumerate(CASES):
        f = folder / f"gentle-stop-{i}.yaml"
        f.write_text(
            f"duration_s: 55\nhost: {{speed_kmh: {host}, set_speed_kmh: 110, profile: iso15622}}\n"
            f"lead:\n  gap_m: safe\n  speed_kmh: {lead}\n"
            f"  events: [{{at_s: 10, brake: {{rate_ms2: {rate}, to_kmh: 0}}}}]\n"
        )
        out.append(load_scenario_file(f)[0])
    return out


def _stopped_gaps(runs, scenarios):
    gaps = []
    for s in scenarios:
        run = runs[runs.scenario == s.name]
        gap = float(np.nanmin(run.gap))
        if gap > 0.0:  # else the run ended at the contact, its record held there
            assert run.speed.iloc[-1] == 0.0 and run.lead_speed.iloc[-1] == 0.0, s.name
        gaps.append(gap)
    return np.array(gaps)


def test_stops_behind_a_lead_braking_gently_to_a_stop(scenarios):
    assert shipped_settings().floor_lead_braking <= min(rate for rate, _, _ in CASES)
    gaps = _stopped_gaps(simulate(scenarios, profile="iso15622"), scenarios)
    assert (gaps >= 2.0).all(), gaps


def test_without_the_stopping_need_below_1_5_ms2_the_host_runs_into_them(scenarios):
    """With the paper's structure (no approach planner) and the threshold it had, the
    relaxed needs brake too late: every one comes closer than 2 m, and one collides."""
    paper = load_yaml(presets()["paper"].read_text(encoding="utf-8"), "paper")
    before = settings_from_mapping(merged(paper, {"floor_lead_braking": 1.5}), "floor 1.5")
    gaps = _stopped_gaps(simulate(scenarios, profile="iso15622", settings=before), scenarios)
    assert (gaps < 2.0).all() and (gaps <= 0.0).any(), gaps  # a run ends at contact: 0


def _drawn(path, host, h, lead, gap, at, rate, grade, mu, noise=None, seed=None):
    """One draw of examples/fuzz.yaml written out as a scenario file at ``path`` and
    loaded: the host at its set speed ``host`` (km/h) and time gap ``h`` (s), the lead
    ``gap`` m ahead at ``lead`` km/h braking at ``rate`` m/s² to a stop from ``at`` s,
    the road's grade (%) and adhesion, and the radar's range noise (m) and the run's
    seed where given."""
    text = (
        f"duration_s: 40\nhost: {{speed_kmh: {host}, set_speed_kmh: {host}, "
        f"time_gap_s: {h}, profile: iso15622}}\n"
        f"lead:\n  gap_m: {gap}\n  speed_kmh: {lead}\n"
        f"  events: [{{at_s: {at}, brake: {{rate_ms2: {rate}, to_kmh: 0}}}}]\n"
        f"road: {{grade_pct: {grade}, adhesion: {mu}}}\n"
    )
    if noise is not None:
        text += f"radar: {{range_noise_m: {noise}}}\nrun: {{seed: {seed}}}\n"
    path.write_text(text)
    return load_scenario_file(path)[0]


#: (host km/h, time gap s, lead km/h, gap m, braking from s, at m/s², grade %, adhesion):
#: random scenarios of examples/fuzz.yaml that collided within authority with a takeover
#: request under 1.5 s ahead (bench/fuzz.py): a host closing fast on a slower lead that
#: brakes at 1.05-1.6 m/s², its stop beyond the floor's horizon, on wet roads and grades
CLOSING = [(133.94, 1.25, 149.2, 92.46, 11.64, 1.36, -4.8, 0.64),
           (145.4, 2.15, 64.37, 135.62, 3.38, 1.35, 3.54, 0.47),
           (140.81, 1.16, 83.97, 141.0, 2.13, 1.26, 3.35, 0.94),
           (117.8, 1.55, 42.33, 105.06, 2.3, 1.05, 3.66, 0.47),
           (146.49, 1.14, 140.09, 142.89, 8.1, 1.61, -7.6, 0.66)]  # fmt: skip


def test_closing_fast_on_a_lead_braking_far_from_its_stop_it_keeps_off_it(tmp_path):
    """The closing speed would be gone before the lead stops, so the floor counts the
    lead's braking however far off its stop (``stopping_need``). It waited for the stop
    to come within its horizon (5 s; the planner's 10 s) and all five collided, braking
    at 1.8-2.5 m/s² where 2.8-3.0 was needed."""
    from fuzzyacc.metrics.suite import run_suite

    scenarios = [_drawn(tmp_path / f"closing-{i}.yaml", *case) for i, case in enumerate(CLOSING)]
    rows = run_suite(scenarios, profile="iso15622")[1]
    assert not any(r["collision"] for r in rows), [r["min_gap_m"] for r in rows]
    assert all(r["max_required_decel"] <= 3.5 for r in rows)  # within authority throughout
    assert min(r["min_gap_m"] for r in rows) >= 2.0


#: (host km/h, time gap s, lead km/h, gap m, braking from s, at m/s², grade %, adhesion,
#: range noise m, seed): random scenarios of examples/fuzz.yaml whose hosts, slowed to
#: 6-9 m/s 5-14 m behind a slower lead, collided when it braked at 7-8 m/s² to a stop,
#: though a command ramping to full braking at the profile's jerk limit from its first
#: braking keeps off it (bench/fuzz.py's check of the car's authority); the last on a
#: wet downhill that gives 3.0 m/s², less than the profile's 3.5
HARD = [
    (60.66, 1.9, 26.37, 21.15, 5.56, 7.53, 0.81, 0.98, 0.173, 1153877300),
    (59.76, 1.54, 24.57, 21.21, 5.03, 7.41, -4.83, 0.85, 0.374, 216404537),
    (76.02, 1.09, 28.82, 38.61, 6.52, 6.96, 0.93, 0.39, 0.494, 747864724),
    (69.35, 1.34, 26.39, 32.31, 5.99, 7.87, -0.36, 0.92, 0.282, 958983698),
    (60.158, 1.118, 33.08, 44.365, 15.048, 7.186, -6.792, 0.444, 0.025, 2012387764),
]


def test_a_need_beyond_authority_comes_on_at_the_profiles_jerk(tmp_path):
    """Behind a lead braking harder than the profile lets the host (and so soon with
    a need beyond it), the command comes down at the profile's jerk limit (5 m/s³ below
    5 m/s), not at the floor's comfort jerk of 2.5 m/s³. At that jerk, on the commits
    before, all five ran into the lead (the first four reached full braking 1.2-1.9 s
    after its first braking; the fifth, whose need stayed inside the profile's 3.5 m/s²
    but beyond the 3.0 its road gives, also with the jerk raised for needs beyond the
    profile alone); now each keeps off it."""
    scenarios = [_drawn(tmp_path / f"hard-{i}.yaml", *case) for i, case in enumerate(HARD)]
    runs = simulate(scenarios, profile="iso15622")
    for s, case in zip(scenarios, HARD, strict=True):
        run = runs[runs.scenario == s.name]
        assert np.nanmin(run.gap) > 0.0, s.name
        t, a_des = run.t.to_numpy(), run.a_des.to_numpy()
        fall = -np.diff(a_des[t > case[4]]) / (t[1] - t[0])  # m/s³
        assert 4.0 < fall.max() <= 5.0 + 1e-9, (s.name, fall.max())
