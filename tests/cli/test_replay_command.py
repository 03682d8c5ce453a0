"""`fuzzyacc replay` and `fuzzyacc platoon` end to end on short excerpts of real traces,
and their one-line errors."""

from __future__ import annotations

import json
import re

import pytest

from fuzzyacc.cli import main
from fuzzyacc.figures import METRIC_KEYS


def test_replay_an_excerpt_writes_json_and_report(tmp_path, pair_excerpts, capsys):
    out, report = tmp_path / "r.jsonl", tmp_path / "r.html"
    assert main(["replay", str(pair_excerpts[1]), "--json", str(out), "--report", str(report)]) == 0
    (row,) = [json.loads(line) for line in out.read_text().splitlines()]
    assert row["trace"] == "040719_platoon7_f3_BMW_X5" and row["duration_s"] == pytest.approx(
        120, abs=0.2
    )
    assert set(METRIC_KEYS) | {"rms_accel", "rms_jerk"} <= set(row["ours"]) == set(row["recorded"])
    assert row["ours"]["collision"] is False
    text = report.read_text()
    markup = re.sub(r"<script.*?</script>", "", text, flags=re.S)  # the page, scripts out
    assert "<img" not in markup and re.search(r"<script[^>]*\bsrc=", text) is None
    (spec,) = _specs(text)
    names = {t["name"] for t in spec["data"]}
    assert {"recorded leader", "ours", "recorded follower", "our safe distance"} <= names
    assert "Least time to collision (s)" in markup  # the catalogue's names in the table
    assert "collision" in capsys.readouterr().out


def _specs(text: str) -> list[dict]:
    found = re.findall(r'<script type="application/json" id="spec-[^"]+">(.*?)</script>', text)
    return [json.loads(body) for body in found]


def test_replay_a_lead_only_csv(tmp_path):
    f = tmp_path / "lead.csv"
    f.write_text("time_s,speed_kmh\n" + "".join(f"{t},{50 + (t > 20) * 20}\n" for t in range(60)))
    out = tmp_path / "r.jsonl"
    assert main(["replay", str(f), "--json", str(out), "--set-speed", "90"]) == 0
    row = json.loads(out.read_text())
    assert row["recorded"] is None and row["set_speed_kmh"] == pytest.approx(90)
    assert row["ours"]["final_speed_kmh"] == pytest.approx(70, abs=1.5)


@pytest.mark.parametrize("source", ["folder", "raw"])
def test_platoon_of_an_excerpt(tmp_path, pair_excerpts, raw_openacc, source):
    trace = pair_excerpts[0].parent if source == "folder" else raw_openacc
    out, report = tmp_path / "p.jsonl", tmp_path / "p.html"
    args = ["platoon", str(trace), "--cars", "4", "--json", str(out), "--report", str(report)]
    assert main([*args, "--no-frequency"]) == 0
    row = json.loads(out.read_text())
    for key in ("ours_l2_ratio", "ours_peak_ratio", "recorded_l2_ratio", "recorded_peak_ratio"):
        assert len(row[key]) == 3
    assert row["collision"] is False and len(row["recorded_runs"]) == 4
    text = report.read_text()
    assert "Our platoon" in text and "recorded production platoon" in text
    (spec,) = _specs(text)
    names = [t["name"] for t in spec["data"]]
    assert [f"our car {k}" for k in range(1, 5)] == [n for n in names if n.startswith("our")]
    assert "<img" not in re.sub(r"<script.*?</script>", "", text, flags=re.S)  # no frequency


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["replay", "platoon99"], "no such trace file, folder or bundled trace"),
        (["platoon", "platoon7", "--cars", "0"], "--cars: must be 1 to 50, got 0"),
        (
            ["replay", "platoon7_f2_Tesla_Model3", "--set-speed", "-5"],
            "--set-speed: must be > 0 km/h",
        ),
    ],
)
def test_bad_arguments_one_line_status_2(args, message, capsys):
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and "Traceback" not in err


def test_truncated_trace_one_line_nothing_written(tmp_path, pair_excerpts, capsys):
    lines = pair_excerpts[0].read_text().splitlines()
    bad = tmp_path / "cut.csv"
    bad.write_text("\n".join(lines[:300]) + "\n" + lines[300][:20])
    out, report = tmp_path / "r.jsonl", tmp_path / "r.html"
    assert main(["replay", str(bad), "--json", str(out), "--report", str(report)]) == 2
    err = capsys.readouterr().err
    assert f"{bad}:301: " in err and "cut short" in err and err.count("\n") == 1
    assert not out.exists() and not report.exists()
