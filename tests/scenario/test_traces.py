"""Trace readers: the bundled pairs, a platoon folder, JRC's raw format, any CSV, and the
errors of truncated or malformed files."""

from __future__ import annotations

import gzip

import numpy as np
import pytest

from fuzzyacc.errors import FormatError
from fuzzyacc.scenario.recorded import (
    bundled_pairs,
    default_set_speed,
    replay_scenario,
    resolve_platoon,
    resolve_traces,
)
from fuzzyacc.scenario.traces import (
    read_csv_trace,
    read_openacc,
    read_pair,
    read_platoon,
    read_trace,
    sniff,
)


def test_every_bundled_pair_reads_on_a_10_hz_base_from_zero():
    pairs = resolve_traces("openacc")
    assert len(pairs) == len(bundled_pairs()) == 6
    for p in pairs:
        assert p.t[0] == 0.0 and np.allclose(np.diff(p.t), 0.1)
        assert p.speeds.shape == (2, p.t.size) and p.gaps.shape == (1, p.t.size)
        assert p.gaps.min() > 2.0 and p.speeds.min() >= 0.0
        assert 900 < p.duration < 1600


def test_the_platoon_chains_head_to_tail():
    tr = resolve_platoon("platoon7")
    assert tr.cars == ("head", "Tesla Model3", "BMW X5", "Audi A6", "Mercedes AClass")
    pairs = resolve_traces("platoon7")
    for k, p in enumerate(pairs, start=1):  # car k's gap and speeds are pair k's
        np.testing.assert_array_equal(tr.gaps[k - 1], p.gaps[0])
        np.testing.assert_array_equal(tr.speeds[k], p.speeds[1])
        np.testing.assert_array_equal(tr.speeds[k - 1], p.speeds[0])


def test_a_folder_of_pairs_in_any_order_is_the_same_platoon(pair_excerpts):
    shuffled = read_platoon(list(reversed(pair_excerpts)))
    folder = read_platoon(pair_excerpts[0].parent)
    np.testing.assert_array_equal(shuffled.speeds, folder.speeds)
    assert folder.speeds.shape[0] == 5 and folder.name == "platoon7"


def test_raw_openacc_reads_the_same_platoon(raw_openacc, pair_excerpts):
    raw = read_openacc(raw_openacc)
    pairs = read_platoon(pair_excerpts)
    assert sniff(raw_openacc) == "openacc"
    assert raw.cars == ("Audi(A8)", "Tesla(Model3)", "BMW(X5)", "Audi(A6)", "Mercedes(A class)")
    assert raw.meta["Distance setting"] == ["-", "min", "min", "min", "min"]
    np.testing.assert_allclose(raw.speeds, pairs.speeds, atol=1e-4)
    np.testing.assert_allclose(raw.gaps, pairs.gaps, atol=1e-4)
    assert raw.t[0] == 0.0  # the file's time starts at 1 s


def test_csv_guesses_columns_and_units(tmp_path):
    f = tmp_path / "lead.csv"
    f.write_text("time,lead_speed_kmh\n0,36\n1,72\n2,72\n")
    tr = read_trace(f)
    assert sniff(f) == "csv" and tr.followers == 0
    np.testing.assert_allclose(tr.speeds[0], [10.0, 20.0, 20.0])
    assert tr.meta["units"]["speed"] == "km/h"


def test_csv_named_columns_time_in_ms_and_speed_from_position(tmp_path):
    f = tmp_path / "lead.csv"
    t_ms = np.arange(0, 5000, 100)
    x = 12.5 * t_ms / 1000.0
    f.write_text("stamp,pos,other\n" + "".join(f"{a},{b},7\n" for a, b in zip(t_ms, x)))
    tr = read_csv_trace(f, time="stamp", position="pos", time_unit="ms")
    np.testing.assert_allclose(tr.speeds[0], 12.5)
    assert tr.duration == pytest.approx(4.9)


def test_uneven_samples_are_resampled_on_the_median_step(tmp_path):
    f = tmp_path / "lead.csv"
    t = [0, 0.1, 0.2, 0.35, 0.4, 0.5]
    f.write_text("t,v_leader\n" + "".join(f"{a},{2 * a}\n" for a in t))
    tr = read_trace(f)
    np.testing.assert_allclose(np.diff(tr.t), 0.1)
    np.testing.assert_allclose(tr.speeds[0], 2 * tr.t)


def test_replay_scenario_starts_where_the_recorded_follower_did():
    tr = resolve_traces("platoon7_f3_BMW_X5")[0]
    s = replay_scenario(tr)
    assert s.speed0 == tr.speeds[1][0] and s.lead_gap0 == tr.gaps[0][0]
    assert s.lead_speeds[100] == tr.speeds[0][100] and s.duration == tr.duration
    assert s.set_speed == default_set_speed(tr)
    # the leader's fastest plus 10 km/h, rounded up to 10 km/h
    assert (s.set_speed * 3.6) % 10 == pytest.approx(0, abs=1e-9)
    assert s.set_speed * 3.6 >= tr.speeds[0].max() * 3.6 + 10


def _pair_text(rows: int = 5) -> str:
    head = (
        "t,x_follower,v_follower,a_follower,x_leader,v_leader,a_leader,leader_length,spacing,dv\n"
    )
    return head + "".join(f"{0.1 * i:.1f},0,10,0,20,10,0,0,20,0\n" for i in range(rows))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (_pair_text()[:-12], "t.csv:6: 6 of 10 columns: the row is cut short"),
        (
            _pair_text().replace("0.2,0,10", "0.2,0,ten", 1),
            "t.csv:4: column 'v_follower' is not a number: 'ten'",
        ),
        (
            _pair_text().replace("0.3,0,10,0,20,10,0,0,20", "0.3,0,10,0,20,10,0,0,", 1),
            "t.csv:5: column 'spacing' is empty",
        ),
        (_pair_text().replace("0.3,", "0.1,", 1), "t.csv:5: time does not increase"),
        (
            _pair_text().replace("0.2,0,10", "0.2,0,-4", 1),
            "t.csv:4: column 'v_follower': negative speed -4 m/s",
        ),
        (_pair_text(1), "t.csv: column 't': 1 sample(s), at least 2 are needed"),
        ("t,v_leader,v_follower\n0,1,1\n", "t.csv:1: missing column(s) spacing of the pair format"),
        ("", "t.csv:1: no header line"),
    ],
)
def test_malformed_pair_files_name_the_file_the_line_and_the_problem(tmp_path, text, message):
    f = tmp_path / "t.csv"
    f.write_text(text)
    with pytest.raises(FormatError) as err:
        read_pair(f)
    assert str(err.value) == str(tmp_path / message)


def test_truncated_gzip_and_raw_errors(tmp_path, raw_openacc):
    gz = tmp_path / "cut.csv.gz"
    gz.write_bytes(gzip.compress(_pair_text(50).encode())[:-30])
    with pytest.raises(FormatError, match="not a readable gzip file"):
        read_pair(gz)
    lines = raw_openacc.read_text().splitlines()
    no_time = tmp_path / "no_time.csv"
    no_time.write_text("\n".join(lines[:5] + lines[6:]))
    with pytest.raises(FormatError, match="no column line starting with 'Time'"):
        read_openacc(no_time)
    cut = tmp_path / "cut.csv"
    cut.write_text("\n".join(lines[:40]) + "\n" + lines[40][:25])
    with pytest.raises(FormatError, match=r"cut\.csv:41: .* the row is cut short"):
        read_trace(cut)
    no_ivs = tmp_path / "no_ivs.csv"
    no_ivs.write_text("\n".join([*lines[:5], lines[5].replace("IVS2", "XYZ"), *lines[6:]]))
    with pytest.raises(FormatError, match=r"missing column\(s\) IVS2"):
        read_openacc(no_ivs)


def test_csv_and_folder_errors(tmp_path, pair_excerpts):
    f = tmp_path / "lead.csv"
    f.write_text("a,b\n0,1\n1,2\n")
    with pytest.raises(FormatError, match="cannot tell which column is the time"):
        read_trace(f)
    with pytest.raises(FormatError, match="no column 'speed_x'"):
        read_csv_trace(f, time="a", speed="speed_x")
    with pytest.raises(
        FormatError, match="cannot tell which column is the lead's speed or position"
    ):
        read_csv_trace(f, time="a")
    with pytest.raises(FormatError, match="speed unit must be one of"):
        read_csv_trace(f, time="a", speed="b", speed_unit="furlong/s")
    with pytest.raises(FormatError, match="do not chain"):
        read_platoon([pair_excerpts[0], pair_excerpts[2]])
    with pytest.raises(FormatError, match="no such trace file, folder or bundled trace"):
        resolve_traces("platoon99")
