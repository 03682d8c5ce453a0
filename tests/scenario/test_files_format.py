"""The scenario format's behaviours, roads, radars and ranges, and its JSON Schema."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import numpy as np
import pytest
import yaml

from fuzzyacc.errors import FormatError
from fuzzyacc.scenario.behaviour import accelerations, ramps
from fuzzyacc.scenario.cycles import drive_cycle
from fuzzyacc.scenario.files import builtin_files, json_schema, load_scenario_file
from fuzzyacc.scenario.library import GROUPS, resolve

DOCS = Path(__file__).resolve().parents[2] / "docs"
HOST = "duration_s: 60\nhost: {speed_kmh: 100, set_speed_kmh: 100}\n"


def _load(tmp_path, text, seed=None, name="s.yaml"):
    f = tmp_path / name
    f.write_text(text)
    return load_scenario_file(f, seed)[0]


def test_brake_and_accelerate_events_are_ramps(tmp_path):
    s = _load(tmp_path, HOST + "lead:\n  gap_m: 40\n  speed_kmh: 100\n  events:\n"
              "    - {at_s: 10, brake: {rate_ms2: 4, to_kmh: 28}}\n"
              "    - {at_s: 30, accelerate: {rate_ms2: 2, to_kmh: 64}}\n")  # fmt: skip
    np.testing.assert_allclose(s.lead_times, [0, 10, 15, 30, 35])
    np.testing.assert_allclose(np.array(s.lead_speeds) * 3.6, [100, 100, 28, 28, 64])


def test_a_change_cut_short_by_the_next_takes_over_where_it_got():
    t, v = ramps(20.0, [(0.0, 1.0, 0.0), (5.0, 2.0, 30.0)])
    np.testing.assert_allclose(t, [0, 5, 12.5])  # 15 -> 30 m/s at 2 m/s²
    np.testing.assert_allclose(v, [20, 15, 30])


def test_acceleration_profile_integrates_and_stops_at_standstill():
    t, v = accelerations(10.0, [0, 4, 10], [1.0, -3.5, 0.5], until=20)
    assert v[1] == pytest.approx(14.0)  # 10 + 1*4
    stop = 4 + 14 / 3.5
    assert t[2] == pytest.approx(stop) and v[2] == 0.0 and v[3] == 0.0
    assert t[-1] == 20 and v[-1] == pytest.approx(5.0)  # 0.5 m/s² for 10 s from rest


def test_cycles_and_traces_drive_vehicles(tmp_path):
    s = _load(tmp_path, HOST + "lead: {gap_m: 5, cycle: {name: hwfet, start_s: 100}}\n")
    t, v = drive_cycle("hwfet")
    assert s.lead_times[0] == 0 and s.lead_speeds[0] == pytest.approx(v[t == 100][0])
    s = _load(tmp_path, HOST + "lead: {gap_m: safe, trace: platoon7_f2_Tesla_Model3}\n")
    assert len(s.lead_times) == 9227 and s.lead_gap0 == -1.0


def test_road_radar_run_and_host(tmp_path):
    host = "host: {speed_kmh: 90, set_speed_kmh: 100, time_gap_s: 2.0, profile: iso15622}\n"
    s = _load(tmp_path, "duration_s: 60\n" + host
              + "road: {grade: {x_m: [0, 100], pct: [0, 6]}, adhesion: 0.4}\n"
              "radar: {range_m: 120, range_noise_m: 0.2, dropout: 0.1, latency_s: 0.1}\n"
              "run: {control_rate_hz: 25, seed: 9}\n")  # fmt: skip
    assert s.road_grade == [0.0, 0.06] and s.adhesion == 0.4
    assert (s.radar.max_range, s.radar.range_noise, s.radar.dropout) == (120, 0.2, 0.1)
    assert s.control_dt == 0.04 and s.seed == 9 and s.time_gap == 2.0
    assert s.profile == "iso15622"


def test_several_vehicles_with_cut_in_and_cut_out(tmp_path):
    s = _load(tmp_path, HOST + "vehicles:\n"
              "  - {gap_m: 30, speed_kmh: 90, events: [{at_s: 20, cut_out: true}]}\n"
              "  - {speed_kmh: 60, events: [{at_s: 5, cut_in: {gap_m: 12}}]}\n")  # fmt: skip
    assert (s.lead_in, s.lead_out, s.lead_gap0) == (0.0, 20.0, 30.0)
    (other,) = s.others
    assert (other.t_in, other.t_out, other.gap0) == (5.0, np.inf, 12.0)


def test_ranges_draw_from_the_seed_reproducibly(tmp_path):
    text = (
        HOST + "run: {seed: 3}\nlead: {gap_m: {min: 20, max: 60}, speed_kmh: {min: 50, max: 90}}\n"
    )
    a, b = _load(tmp_path, text), _load(tmp_path, text)
    assert a.lead_gap0 == b.lead_gap0 and 20 <= a.lead_gap0 <= 60
    c = _load(tmp_path, text, seed=4)
    assert c.lead_gap0 != a.lead_gap0 and c.seed == 4
    # a field's draw depends on its path and the seed, not on the other ranges
    d = _load(tmp_path, HOST + "run: {seed: 3}\nlead: {gap_m: {min: 20, max: 60}, speed_kmh: 70}\n")
    assert d.lead_gap0 == a.lead_gap0


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("lead: {gap_m: {min: -5, max: 10}, speed_kmh: 50}\n", r"lead.gap_m: .*greater than 0"),
        (
            "lead: {gap_m: {min: 50, max: 10}, speed_kmh: 50}\n",
            r"lead.gap_m: a range needs min <= max",
        ),
        ("run: {control_rate_hz: 100}\n", r"run: .*whole number of the plant's 4 ms steps"),
        (
            "lead: {gap_m: 5, speed_kmh: 1}\nvehicles: [{gap_m: 5, speed_kmh: 1}]\n",
            "lead .* or vehicles",
        ),
        (
            "lead: {gap_m: 5, cycle: udds, profile: {t_s: [0], speed_kmh: [1]}}\n",
            "one behaviour per vehicle",
        ),
        ("lead: {gap_m: 5}\n", r"lead: .*speed_kmh: needed"),
        ("lead: {speed_kmh: 5}\n", r"lead: .*gap_m: needed"),
        ("lead: {gap_m: 5, speed_kmh: 5, events: [{at_s: 1}]}\n", "an event is one of"),
        ("lead: {gap_m: 5, cycle: nedc}\n", r"lead.cycle"),
        ("road: {grade_pct: 40}\n", r"road.grade_pct: .*less than or equal to 30"),
        ("radar: {dropout: 1.0}\n", r"radar.dropout: .*less than 1"),
    ],
)
def test_format_errors_name_the_field(tmp_path, text, message):
    with pytest.raises(FormatError, match=message):
        _load(tmp_path, HOST + text)


def test_the_standard_suite_covers_what_acc_users_test():
    names = GROUPS["standard"]
    assert len(names) >= 20
    for prefix in ("follow-", "approach-slower", "approach-stopped", "lead-brake-", "cut-in-",
                   "cut-out-", "stop-and-go", "cycle-", "grade-up", "grade-down",
                   "low-adhesion", "radar-noisy", "radar-dropouts"):  # fmt: skip
        assert any(n.startswith(prefix) for n in names), prefix
    beyond = [s.name for s, _ in resolve("standard") if s.beyond_authority]
    assert set(beyond) >= {"approach-stopped-130kmh", "lead-brake-8ms2", "cut-in-close-slow"}


def test_every_bundled_file_validates_against_the_published_schema():
    schema = json_schema()
    assert json.loads((DOCS / "scenario.schema.json").read_text()) == schema  # docs are current
    validator = jsonschema.Draft202012Validator(schema)
    for f in builtin_files().values():
        validator.validate(yaml.safe_load(f.read_text(encoding="utf-8")))
    with pytest.raises(jsonschema.ValidationError):
        validator.validate({"duration_s": 10, "host": {"speed_kmh": 1, "set_speed_kmh": 2}, "x": 1})
    validator.validate(
        {"duration_s": {"min": 5, "max": 9}, "host": {"speed_kmh": 1, "set_speed_kmh": 2}}
    )


def test_host_vehicle_by_name_or_file(tmp_path):
    s = _load(tmp_path, "duration_s: 5\nhost: {speed_kmh: 50, set_speed_kmh: 50, "
              "vehicle: c-class-hatchback}\n")  # fmt: skip
    assert s.vehicle == "c-class-hatchback"
    with pytest.raises(FormatError, match=r"s.yaml: host.vehicle: .*no such vehicle"):
        _load(tmp_path, "duration_s: 5\nhost: {speed_kmh: 50, set_speed_kmh: 50, vehicle: bus}\n")
