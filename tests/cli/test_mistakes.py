"""Typical mistakes and the one line each gets: exit status 2, the nearest valid choice
where there is one, nothing on standard output, nothing written."""

from __future__ import annotations

from importlib import resources

import pytest

from fuzzyacc.cli import main

SCENARIO = "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\n"
VEHICLE = (resources.files("fuzzyacc") / "data" / "vehicles" / "c-class-hatchback.yaml").read_text()
SWEEP = "base: paper-fc-cutin\nsamples: 2\nparameters:\n  host.speed_kmh: {min: 60, max: 80}\n"

FILES = {
    "sped.yaml": SCENARIO.replace("set_speed_kmh", "set_sped_kmh"),
    "adhesion.yaml": SCENARIO + "road: {adhesoin: 0.5}\n",
    "settings.yaml": "folowing: {base_gains: [0.03, 0.0, 0.3]}\n",
    "car.yaml": VEHICLE.replace("  mass: ", "  mas: ", 1),
    "sweep.yaml": SWEEP.replace("samples", "sample"),
    "good-sweep.yaml": SWEEP,
    "a-file": "not a folder\n",
}

#: the command (``{d}``: the test's folder) and what its one line must say
MISTAKES = [
    ("run papr", "papr: no such scenario file, built-in scenario or group (did you mean paper?)"),
    ("rnu paper", "invalid choice 'rnu' (did you mean run?)"),
    (
        "run paper --profle paper",
        "unrecognized arguments: --profle paper (did you mean --profile?)",
    ),
    ("run paper --profile papr", "--profile: invalid choice 'papr' (did you mean paper?)"),
    ("run paper --controller fuzy-pid", "invalid choice 'fuzy-pid' (did you mean fuzzy-pid?)"),
    ("compare --controllers pid,mcp", "unknown controller 'mcp' (did you mean mpc?)"),
    (
        "suite standrd",
        "standrd: no such scenario file, built-in scenario or group (did you mean standard?)",
    ),
    ("list scenaros", "invalid choice 'scenaros' (did you mean scenarios?)"),
    (
        "vehicle c-clas-hatchback --no-tracking",
        "no such vehicle file or built-in vehicle (did you mean c-class-hatchback?)",
    ),
    ("fuzzy eval fc-papr", "no built-in engine of that name (did you mean fc-paper?)"),
    ("replay openac", "no such trace file, folder or bundled trace (did you mean openacc?)"),
    ("platoon platon7", "(did you mean platoon7?)"),
    (
        "run {d}/sped.yaml",
        "sped.yaml: host.set_sped_kmh: unknown key (did you mean set_speed_kmh?)",
    ),
    ("run {d}/adhesion.yaml", "adhesion.yaml: road.adhesoin: unknown key (did you mean adhesion?)"),
    (
        "run paper --settings {d}/settings.yaml",
        "settings.yaml: folowing: unknown key (did you mean following?)",
    ),
    ("vehicle {d}/car.yaml --no-tracking", "car.yaml: body.mas: unknown key (did you mean mass?)"),
    (
        "sweep {d}/sweep.yaml --out {d}/s.parquet",
        "sweep.yaml: sample: unknown key (did you mean samples?)",
    ),
    ("run {d}/no-such.yaml", "no-such.yaml: No such file or directory"),
    ("run paper --settings {d}/none.yaml", "none.yaml: No such file or directory"),
    ("run paper --out /proc/fuzzyacc-out", "--out: cannot write /proc/fuzzyacc-out"),
    ("suite paper --json {d}/a-file/x.jsonl", "--json: cannot write"),
    ("run paper --json {d}", "--json: {d} is a folder, not a file"),
    ("sweep {d}/good-sweep.yaml --out {d}/s.csv", "--out: a .parquet file, got"),
    ("fuzzy eval fc-paper --input E2", "--input: expected NAME=VALUE, got 'E2'"),
    ("fuzzy eval fc-paper --input E3=0 --input Vr=0", "unknown ['E3'] (did you mean E2?)"),
    ("suite paper --seed -1", "--seed: must be >= 0, got -1"),
    ("platoon platoon7 --cars 0", "--cars: must be 1 to 50, got 0"),
]


@pytest.mark.parametrize("command, message", MISTAKES, ids=[m[0] for m in MISTAKES])
def test_a_mistake_gets_one_line(tmp_path, capsys, command, message):
    for name, text in FILES.items():
        (tmp_path / name).write_text(text)
    before = sorted(tmp_path.iterdir())
    argv = command.format(d=tmp_path).split()
    try:
        code = main(argv)
    except SystemExit as stop:  # the parser's errors
        code = stop.code
    out, err = capsys.readouterr()
    assert code == 2
    assert message.format(d=tmp_path) in err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert out == ""
    assert sorted(tmp_path.iterdir()) == before  # nothing written


def test_the_table_is_of_twenty_mistakes_or_more():
    assert len(MISTAKES) >= 20 and len({c for c, _ in MISTAKES}) == len(MISTAKES)


def test_an_internal_error_is_one_line_and_status_1(monkeypatch, capsys):
    from fuzzyacc.cli import listing

    monkeypatch.setattr(listing, "_profiles", lambda: 1 / 0)
    assert main(["list", "profiles"]) == 1
    err = capsys.readouterr().err
    assert "internal error (ZeroDivisionError" in err and "--debug" in err
    assert err.count("\n") == 1
    with pytest.raises(ZeroDivisionError):
        main(["--debug", "list", "profiles"])
