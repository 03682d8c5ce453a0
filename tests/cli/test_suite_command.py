"""`fuzzyacc suite standard`: every scenario within ACC's authority without a collision,
a takeover request before any collision beyond it; the JSON, and the interactive HTML
report, worked in by an offline headless Chromium. And the broken-file corpus: one line,
status 2."""

from __future__ import annotations

import base64
import json
import re

import numpy as np
import pytest

from fuzzyacc.cli import main
from fuzzyacc.figures import METRIC_KEYS
from fuzzyacc.metrics.status import rank, severity, status
from fuzzyacc.scenario.library import GROUPS


@pytest.fixture(scope="module")
def suite(tmp_path_factory):
    out = tmp_path_factory.mktemp("suite")
    json_path, report = out / "standard.jsonl", out / "report.html"
    assert main(["suite", "standard", "--json", str(json_path), "--report", str(report)]) == 0
    rows = [json.loads(line) for line in json_path.read_text().splitlines()]
    return rows, report


def test_no_collision_within_authority_and_a_takeover_request_beyond(suite):
    rows, _ = suite
    assert [r["scenario"] for r in rows] == GROUPS["standard"] and len(rows) >= 20
    within = [r for r in rows if not r["beyond_authority"]]
    beyond = [r for r in rows if r["beyond_authority"]]
    assert within and beyond
    for r in within:
        assert r["collision"] is False and r["collision_s"] is None, r["scenario"]
    for r in beyond:
        tor = r["takeover_request_s"]
        assert tor is not None, r["scenario"]
        assert r["collision_s"] is None or tor < r["collision_s"], r["scenario"]
    assert all(r["safety_pass"] for r in rows)


def test_json_keys(suite):
    rows, _ = suite
    need = set(METRIC_KEYS) | {"beyond_authority", "takeover_request_s", "collision_s",
                               "time_gap_below_s", "takeover_requests", "min_decel_2s",
                               "iso_ok", "rms_spacing_error_m", "rms_speed_error_kmh",
                               "settling_time_s", "overshoot"}  # fmt: skip
    for r in rows:
        assert need <= set(r), need - set(r)


def _specs(text: str) -> dict:
    """Each interactive figure's plotly.js specification in a report, by its key."""
    found = re.findall(r'<script type="application/json" id="spec-([^"]+)">(.*?)</script>', text)
    return {key: json.loads(body) for key, body in found}


def _decoded(typed: dict) -> np.ndarray:
    assert typed["dtype"] == "f4"
    return np.frombuffer(base64.b64decode(typed["bdata"]), dtype="<f4")


def test_the_report_is_self_contained_worst_first_with_every_figure(suite):
    rows, report = suite
    text = report.read_text()
    # plotly.js inline, nothing to fetch: no script, style or image from elsewhere
    markup = re.sub(r"<script.*?</script>", "", text, flags=re.S)  # the page, scripts out
    assert re.search(r"<script[^>]*\bsrc=", text) is None and "<link" not in markup
    assert re.search(r"""(src|href)=["']?(https?:)?//""", markup) is None
    assert "<img" not in markup  # figures are drawn, not embedded pictures
    summary = text[text.index('<table class="summary">') : text.index("</table>")]
    order = re.findall(r'data-target="s-([^"]+)"', summary)
    assert sorted(order) == sorted(r["scenario"] for r in rows)
    by_name = {r["scenario"]: r for r in rows}
    ranks = [rank(by_name[name]) for name in order]
    assert ranks == sorted(ranks) and ranks[0] < ranks[-1]  # worst first, not all alike
    specs = _specs(text)
    assert len(specs) == len(rows)
    for r in rows:
        assert f'<section id="s-{r["scenario"]}">' in text
        assert f'<td class="{severity(r)}">{status(r)}</td>' in summary
    for spec in specs.values():
        for trace in spec["data"]:
            x, y = _decoded(trace["x"]), _decoded(trace["y"])
            assert x.size == y.size and np.all(np.diff(x) > 0)
    collided = [k for k, r in enumerate(rows) if r["collision_s"] is not None]
    assert collided  # the suite's beyond-authority cases, marked in their figures
    for k in collided:
        notes = [a["text"] for a in specs[str(k)]["layout"]["annotations"]]
        assert "collision" in notes and "takeover request" in notes


def test_a_user_works_in_the_report_offline(suite, work_in_report):
    _, report = suite
    work_in_report(report, "vehicle ahead")


def test_the_report_has_a_progress_callback(suite):
    from fuzzyacc.metrics.suite import run_suite
    from fuzzyacc.report.suite import suite_report
    from fuzzyacc.scenario.library import resolve

    cases = resolve("paper")
    runs, rows = run_suite([s for s, _ in cases])
    calls = []
    suite_report("t", "h", cases, runs, rows, progress=lambda *a: calls.append(a))
    assert calls == [(k + 1, len(rows)) for k in range(len(rows))]


def _corpus(tmp_path) -> dict:
    """Broken scenario files, by what is wrong with them."""
    host = "host: {speed_kmh: 80, set_speed_kmh: 100}\n"
    with_host = "duration_s: 30\nhost: {speed_kmh: 80, set_speed_kmh: 100, "
    ok = "duration_s: 30\n" + host
    lead = ok + "lead: {gap_m: 30, speed_kmh: 60"
    texts = {
        "empty": "",
        "only a comment": "# nothing\n",
        "a list": "- 1\n- 2\n",
        "a number": "42\n",
        "bad yaml": "duration_s: [30\n" + host,
        "tab indent": "duration_s: 30\nhost:\n\tspeed_kmh: 80\n",
        "no duration": host,
        "no host": "duration_s: 30\n",
        "negative duration": "duration_s: -5\n" + host,
        "zero duration": "duration_s: 0\n" + host,
        "duration too long": "duration_s: 1e9\n" + host,
        "duration a string": "duration_s: thirty\n" + host,
        "duration as unit text": "duration_s: 30 s\n" + host,
        "speed in m/s key": "duration_s: 30\nhost: {speed_ms: 22, set_speed_kmh: 100}\n",
        "negative set speed": "duration_s: 30\nhost: {speed_kmh: 80, set_speed_kmh: -100}\n",
        "unknown top key": ok + "weather: rain\n",
        "unknown host key": with_host + "colour: red}\n",
        "unknown policy": with_host + "policy: psychic}\n",
        "unknown profile": with_host + "profile: race}\n",
        "negative gap": lead.replace("gap_m: 30", "gap_m: -5") + "}\n",
        "gap a word": lead.replace("gap_m: 30", "gap_m: far") + "}\n",
        "lead speed a list": lead.replace("speed_kmh: 60", "speed_kmh: [60]") + "}\n",
        "profile unequal": ok + "lead: {gap_m: 30, profile: {t_s: [0, 5], speed_kmh: [50]}}\n",
        "profile not from 0": ok
        + "lead: {gap_m: 30, profile: {t_s: [2, 5], speed_kmh: [50, 40]}}\n",
        "profile backwards": ok
        + "lead: {gap_m: 30, profile: {t_s: [0, 5, 4], speed_kmh: [1, 2, 3]}}\n",
        "event without kind": lead + ", events: [{at_s: 3}]}\n",
        "event negative rate": lead + ", events: [{at_s: 3, brake: {rate_ms2: -2, to_kmh: 0}}]}\n",
        "two cut-ins": lead + ", events: [{at_s: 3, cut_in: true}, {at_s: 5, cut_in: true}]}\n",
        "cut out before in": ok + "lead: {gap_m: 30, speed_kmh: 60, in_lane_s: [10, 5]}\n",
        "unknown cycle": ok + "lead: {gap_m: 5, cycle: nedc}\n",
        "missing trace": ok + "lead: {gap_m: 5, trace: no-such-trace.csv}\n",
        "range upside down": ok + "lead: {gap_m: {min: 50, max: 10}, speed_kmh: 60}\n",
        "range with extra": ok + "lead: {gap_m: {min: 5, max: 10, mode: 7}, speed_kmh: 60}\n",
        "grade too steep": ok + "road: {grade_pct: 45}\n",
        "adhesion zero": ok + "road: {adhesion: 0}\n",
        "dropout one": ok + "radar: {dropout: 1}\n",
        "latency negative": ok + "radar: {latency_s: -0.1}\n",
        "control rate": ok + "run: {control_rate_hz: 60}\n",
        "seed negative": ok + "run: {seed: -1}\n",
        "reference unknown figure": ok + "reference: {source: x, figures: {top_speed: 3}}\n",
        "lead and vehicles": lead + "}\nvehicles: [{gap_m: 5, speed_kmh: 1}]\n",
    }
    files = {}
    for what, text in texts.items():
        f = tmp_path / (what.replace(" ", "-").replace("/", "-") + ".yaml")
        f.write_text(text, encoding="utf-8")
        files[what] = f
    junk = tmp_path / "binary-junk.yaml"
    junk.write_bytes(bytes(range(256)) * 8)
    files["binary junk"] = junk
    latin = tmp_path / "latin-1.yaml"
    latin.write_bytes("duration_s: 30\ndescription: caf\xe9\n".encode("latin-1") + host.encode())
    files["not utf-8"] = latin
    big = tmp_path / "big.yaml"
    with big.open("wb") as fh:
        fh.write(ok.encode())
        fh.write(b"# " + b"x" * (50 * 2**20) + b"\n")
    files["50 MB"] = big
    return files


def test_every_broken_file_gets_one_line_and_status_2(tmp_path, capsys):
    files = _corpus(tmp_path)
    assert len(files) >= 30
    out = tmp_path / "out"
    for what, f in files.items():
        for command in (
            ["run", str(f), "--out", str(out)],
            ["suite", str(f), "--json", str(out / "x.jsonl")],
        ):
            assert main(command) == 2, what
            err = capsys.readouterr().err
            assert err.count("\n") == 1 and "Traceback" not in err, (what, err)
            assert str(f) in err or f.name in err, (what, err)
    assert not out.exists()


def test_progress_bar_only_in_a_terminal(monkeypatch):
    from fuzzyacc.cli import common as cli

    assert cli.progress("x") == (None, None)  # pytest's stderr is not a terminal
    monkeypatch.setattr(cli.sys.stderr, "isatty", lambda: True, raising=False)
    monkeypatch.setenv("CI", "true")
    assert cli.progress("x") == (None, None)
    monkeypatch.delenv("CI")
    bar, update = cli.progress("x")
    update(3, 10)
    bar.stop()


def test_a_peer_runs_the_suite_too(tmp_path):
    out = tmp_path / "idm.jsonl"
    assert main(["suite", "paper", "--controller", "idm", "--json", str(out)]) == 0
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["controller"] for r in rows] == ["idm"] * len(GROUPS["paper"])
    assert all(r["step_cost_us"] > 0 and r["collision"] is False for r in rows)
