"""Malformed files, of every kind a user hands the CLI, each answered the same way: exit
status 2, one line naming the file and the field (or line), nothing on standard output,
nothing written, in bounded time. Each entry of CASES is a mechanism: numbers that are
not finite or not numbers, keys given twice, YAML that expands without bound or nests
without end, sizes without bound, paths out of the file's folder, speeds no vehicle
has, names that repeat in a run; GENERATED puts every kind of bad value in field after
field of scenario, settings and vehicle files (167 files in all). The whole corpus, run
in one process, takes under 500 MB of resident memory beyond the process's own."""

from __future__ import annotations

import copy
import subprocess
import sys
import time
from importlib import resources
from pathlib import Path

import pytest

from fuzzyacc.cli import main

SCENARIO = "duration_s: 10\nhost: {speed_kmh: 50, set_speed_kmh: 60}\n"
LEAD = SCENARIO + "lead: {gap_m: 40, speed_kmh: 40}\n"
SETTINGS = "following:\n  base_gains: [0.25, 0.0015, 0.9]\n"
SWEEP = (
    "base: paper-fc-cutin\nsamples: 2\nparameters:\n  scenario.host.speed_kmh: {min: 60, max: 80}\n"
)
_DATA = resources.files("fuzzyacc") / "data"
VEHICLE = (_DATA / "vehicles" / "c-class-hatchback.yaml").read_text()
ENGINE = (_DATA / "fuzzy" / "fc-paper.yaml").read_text()
FIS = (Path(__file__).parents[2] / "examples" / "tipper.fis").read_text()


def _laughs(levels: int = 9) -> str:
    """A dozen lines that expand to 9 ** levels values."""
    out = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
    for k in range(1, levels + 1):
        out += f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 9) + "]\n"
    return out


#: (file name, its text, the command with {f} for the file, what the one line says)
# fmt: off
CASES = [
    # numbers that are not finite
    ("nan-gain.yaml", SETTINGS.replace("0.25", ".nan"), "run paper --settings {f}",
     "following.base_gains[0]: NaN is not accepted"),
    ("inf-gain.yaml", SETTINGS.replace("0.25", ".inf"), "run paper --settings {f}",
     "following.base_gains[0]: Input should be a finite number"),
    ("nan-scale.yaml", "following:\n  output_scale: [.nan, 0.0, 0.3]\n",
     "run paper --settings {f}", "following.output_scale[0]: NaN is not accepted"),
    ("nan-limit.yaml", "following:\n  error_limits: [-4.0, .nan]\n",
     "run paper --settings {f}", "following.error_limits[1]: NaN is not accepted"),
    ("inf-filter.yaml", "following:\n  derivative_filter: .inf\n", "run paper --settings {f}",
     "following.derivative_filter: Input should be a finite number"),
    ("nan-host.yaml", SCENARIO.replace("50,", ".nan,"), "run {f}",
     "host.speed_kmh: NaN is not accepted"),
    ("inf-duration.yaml", SCENARIO.replace("10", ".inf"), "run {f}",
     "duration_s: Input should be a finite number"),
    ("nan-gap.yaml", LEAD.replace("gap_m: 40", "gap_m: .nan"), "run {f}",
     "lead.gap_m: NaN is not accepted"),
    ("nan-mass.yaml", VEHICLE.replace("  mass: ", "  mass: .nan #", 1),
     "vehicle {f} --no-tracking", "body.mass: NaN is not accepted"),
    ("inf-mass.yaml", VEHICLE.replace("  mass: ", "  mass: .inf #", 1),
     "vehicle {f} --no-tracking", "body.mass: Input should be a finite number"),
    ("nan-range.yaml", SWEEP.replace("max: 80", "max: .nan"), "sweep {f} --out {d}/s.parquet",
     "parameters.scenario.host.speed_kmh.max: NaN is not accepted"),
    ("inf-range.yaml", SWEEP.replace("max: 80", "max: .inf"), "sweep {f} --out {d}/s.parquet",
     "Input should be a finite number"),
    ("nan-engine.yaml", ENGINE.replace("range: [-3, 3]", "range: [-3, .nan]", 1),
     "fuzzy eval {f} --input E2=0", "NaN is not accepted"),
    ("nan-range.fis", FIS.replace("Range=[0 10]", "Range=[0 nan]", 1),
     "fuzzy eval {f} --input service=0 --input food=0", ":16: expected finite numbers"),
    # not numbers at all
    ("text-count.fis", FIS.replace("NumInputs=2", "NumInputs=two"),
     "fuzzy eval {f} --input service=0 --input food=0",
     ":5: NumInputs: expected a whole number, got 'two'"),
    ("true-filter.yaml", "following:\n  derivative_filter: true\n", "run paper --settings {f}",
     "following.derivative_filter: Input should be a valid number, got True"),
    ("text-gain.yaml", "following:\n  base_gains: ['0.25', 0.0015, 0.9]\n",
     "run paper --settings {f}", "following.base_gains[0]: Input should be a valid number"),
    ("true-duration.yaml", SCENARIO.replace("10", "true"), "run {f}",
     "duration_s: Input should be a valid number, got True"),
    ("binary-speed.yaml", SCENARIO.replace("50,", "!!binary NTA=,"), "run {f}",
     "!!binary is not accepted"),
    ("text-mass.yaml", VEHICLE.replace("  mass: ", "  mass: '1300' #", 1),
     "vehicle {f} --no-tracking", "body.mass: Input should be a valid number"),
    ("true-samples.yaml", SWEEP.replace("min: 60", "min: true"), "sweep {f} --out {d}/s.parquet",
     "Input should be a valid number, got True"),
    # keys given twice (YAML keeps the last in silence)
    ("twice-scenario.yaml", SCENARIO + "duration_s: 20\n", "run {f}",
     ":3: key 'duration_s' given twice"),
    ("twice-settings.yaml", "following:\n  derivative_filter: 0.3\n  derivative_filter: 0.1\n",
     "run paper --settings {f}", ":3: key 'derivative_filter' given twice"),
    ("twice-sweep.yaml", SWEEP + "samples: 3\n", "sweep {f} --out {d}/s.parquet",
     ":5: key 'samples' given twice"),
    ("twice-vehicle.yaml", VEHICLE + "brakes: {}\n", "vehicle {f} --no-tracking",
     "key 'brakes' given twice"),
    ("twice-engine.yaml", ENGINE + "inputs: {}\n", "fuzzy eval {f} --input E2=0",
     "key 'inputs' given twice"),
    # documents that expand or nest without bound
    ("laughs-scenario.yaml", _laughs() + SCENARIO, "run {f}",
     "expands to more than 1,000,000 values"),
    ("laughs-sweep.yaml", _laughs() + SWEEP, "sweep {f} --out {d}/s.parquet",
     "expands to more than 1,000,000 values"),
    ("laughs-settings.yaml", _laughs(), "run paper --settings {f}",
     "expands to more than 1,000,000 values"),
    ("laughs-engine.yaml", _laughs() + ENGINE, "fuzzy eval {f} --input E2=0",
     "expands to more than 1,000,000 values"),
    ("deep-scenario.yaml", "a: " + "[" * 20000 + "]" * 20000 + "\n" + SCENARIO, "run {f}",
     "nested too deeply"),
    ("deep-settings.yaml", "{a: " * 20000 + "1" + "}" * 20000 + "\n",
     "run paper --settings {f}", "nested too deeply"),
    # sizes a file sets, bounded before anything is allocated
    ("big-table.yaml", "gain_table: 200000\n", "run paper --settings {f}",
     "gain_table: Input should be less than or equal to 1001"),
    ("fine-engine.yaml", ENGINE.replace("Kp: {range: [-3, 3], terms: *seven}",
                                        "Kp: {range: [-3, 3], terms: *seven, resolution: 1e9}"),
     "fuzzy eval {f} --input E2=0 --input Vr=0", "resolution must be 1 to 10,000,000"),
    ("big-grid.yaml", "base: paper-fc-cutin\nmode: grid\nparameters:\n" + "".join(
        f"  scenario.{k}: [{', '.join(map(str, range(1, 301)))}]\n"
        for k in ("host.speed_kmh", "lead.gap_m", "lead.speed_kmh")),
     "sweep {f} --out {d}/s.parquet", "a grid of 27,000,000 samples, more than 10,000,000"),
    ("long.csv", "time,speed\n0,10\n100000000,10\n", "replay {f}",
     "column 't': the trace lasts 1e+08 s, more than 4 h"),
    # a trace column given twice: which one is meant is a guess
    ("twice.csv", "time,speed,speed\n0,1,2\n1,1,2\n", "replay {f}",
     ":1: column 'speed' given twice"),
    # files named inside a file: beside it or below it, never elsewhere
    ("abs-vehicle.yaml", SCENARIO.replace("60}", "60, vehicle: /etc/passwd}"), "run {f}",
     "host.vehicle: an absolute path"),
    ("up-vehicle.yaml", SCENARIO.replace("60}", "60, vehicle: ../../../../../etc/passwd}"),
     "run {f}", "host.vehicle: '../../../../../etc/passwd' leads outside"),
    ("abs-trace.yaml", SCENARIO + "lead: {gap_m: 30, trace: /etc/passwd}\n", "run {f}",
     "lead.trace: an absolute path"),
    ("abs-base.yaml", SWEEP.replace("base: paper-fc-cutin", "base: /etc/passwd"),
     "sweep {f} --out {d}/s.parquet", "base: an absolute path"),
    ("up-base.yaml", SWEEP.replace("base: paper-fc-cutin", "base: ../../../../../etc/passwd"),
     "sweep {f} --out {d}/s.parquet", "leads outside this file's folder"),
    ("abs-engine.yaml", "following:\n  engine: /etc/fc.fll\n", "run paper --settings {f}",
     "following.engine: an absolute path"),
    # a scenario's name names its figure files
    ("up-name.yaml", "name: ../../escaped\n" + SCENARIO, "run {f} --out {d}/out",
     "name: a name may not start with a dot or hold a folder separator"),
    # speeds no road vehicle has
    ("fast-host.yaml", SCENARIO.replace("50,", "1e308,"), "run {f}",
     "host.speed_kmh: Input should be less than or equal to 400"),
    ("fast-set.yaml", SCENARIO.replace("60}", "1e6}"), "run {f}",
     "host.set_speed_kmh: Input should be less than or equal to 400"),
    ("fast-lead.yaml", LEAD.replace("speed_kmh: 40", "speed_kmh: 5000"), "run {f}",
     "lead.speed_kmh: Input should be less than or equal to 400"),
]
# fmt: on


@pytest.mark.parametrize("name, text, command, message", CASES, ids=[c[0] for c in CASES])
def test_a_malformed_file_gets_one_line(tmp_path, capsys, name, text, command, message):
    _answered_in_one_line(tmp_path, capsys, name, text, command, message)


def _answered_in_one_line(tmp_path, capsys, name, text, command, message):
    """Run ``command`` on the file ``name`` holding ``text``: status 2, one line with
    the file's name and ``message``, nothing on stdout, nothing written, under 5 s of
    this process's CPU time (the work it did: a shared machine's load leaves it be)."""
    path = tmp_path / name
    path.write_text(text)
    before = sorted(tmp_path.iterdir())
    start = time.process_time()
    try:
        code = main(command.format(f=path, d=tmp_path).split())
    except SystemExit as stop:
        code = stop.code
    spent = time.process_time() - start
    out, err = capsys.readouterr()
    assert code == 2, err
    assert name in err and message in err, err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert out == ""
    assert sorted(tmp_path.iterdir()) == before  # nothing written
    assert spent < 5.0  # bounded: no expansion, no run


def test_two_scenarios_of_one_name_in_a_folder_are_refused(tmp_path, capsys):
    for name in ("a.yaml", "b.yaml"):
        (tmp_path / name).write_text("name: same\n" + SCENARIO)
    assert main(["run", str(tmp_path), "--json", str(tmp_path / "x.jsonl")]) == 2
    err = capsys.readouterr().err
    assert "b.yaml: name: 'same' is also a.yaml's; names are unique in a run" in err
    assert not (tmp_path / "x.jsonl").exists()


def test_the_corpus_covers_every_kind_of_file():
    kinds = {c[2].split()[0] + (" --settings" if "--settings" in c[2] else "") for c in CASES}
    assert kinds == {"run", "run --settings", "vehicle", "sweep", "fuzzy", "replay"}
    assert len({c[0] for c in CASES}) == len(CASES)


#: every kind of bad value, put in field after field of each kind of file: the shared
#: number type and loader must answer each the same way, naming the field
BAD_VALUES = {"nan": ".nan", "inf": "-.inf", "true": "true", "text": "'1e3 m'", "list": "[1, 2]"}
SCENARIO_FIELDS = [
    "duration_s",
    "host.speed_kmh",
    "host.set_speed_kmh",
    "host.time_gap_s",
    "lead.gap_m",
    "lead.speed_kmh",
    "road.grade_pct",
    "road.adhesion",
    "radar.range_m",
    "radar.dropout",
    "radar.latency_s",
    "radar.range_noise_m",
]
SETTINGS_FIELDS = [
    "floor_jerk",
    "target_hold",
    "following.derivative_filter",
    "following.integral_band",
    "cruise.derivative_filter",
    "approach.margin",
    "approach.jerk",
    "standstill.hold_accel",
]
VEHICLE_FIELDS = ["body.mass", "body.cg_height", "road.air_density", "wheels.rolling_radius"]
_FULL_SCENARIO = {"duration_s": 10, "host": {"speed_kmh": 50, "set_speed_kmh": 60,
                  "time_gap_s": 1.5}, "lead": {"gap_m": 40, "speed_kmh": 40},
                  "road": {"grade_pct": 1, "adhesion": 0.9},
                  "radar": {"range_m": 150, "dropout": 0.1, "latency_s": 0.1,
                            "range_noise_m": 0.1}}  # fmt: skip


def _with(doc: dict, field: str, value: str) -> str:
    """``doc`` as YAML with ``field`` (a dotted path) set to the YAML text ``value``."""
    import yaml

    doc = copy.deepcopy(doc)
    node = doc
    keys = field.split(".")
    for key in keys[:-1]:
        node = node.setdefault(key, {})
    node[keys[-1]] = yaml.safe_load(f"x: {value}")["x"]
    return yaml.safe_dump(doc, sort_keys=False)


def _vehicle_with(field: str, value: str) -> str:
    section, key = field.split(".")
    lines, inside = [], False
    for line in VEHICLE.splitlines():
        inside = (line == f"{section}:") or (inside and line.startswith("  "))
        if inside and line.startswith(f"  {key}:"):
            line = f"  {key}: {value}"
        lines.append(line)
    return "\n".join(lines) + "\n"


GENERATED = (
    [(f"{f}-{b}.yaml", _with(_FULL_SCENARIO, f, v), "run {f}", f)
     for f in SCENARIO_FIELDS for b, v in BAD_VALUES.items()]
    + [(f"settings-{f}-{b}.yaml", _with({}, f, v), "run paper --settings {f}", f)
       for f in SETTINGS_FIELDS for b, v in BAD_VALUES.items()]
    + [(f"vehicle-{f}-{b}.yaml", _vehicle_with(f, v), "vehicle {f} --no-tracking", f)
       for f in VEHICLE_FIELDS for b, v in BAD_VALUES.items()]
)  # fmt: skip


@pytest.mark.parametrize("name, text, command, field", GENERATED, ids=[g[0] for g in GENERATED])
def test_a_bad_value_in_any_field_gets_one_line_naming_it(tmp_path, capsys, name, text,
                                                          command, field):  # fmt: skip
    _answered_in_one_line(tmp_path, capsys, name, text, command, field)


def test_the_corpus_holds_over_a_hundred_files():
    assert len(CASES) + len(GENERATED) >= 100


#: run in a process of its own: every file of the corpus answered in turn, then its
#: resident memory (MB) when the corpus began and the most it held while answering (the
#: kernel's high-water mark, reset once the imports are done: an import on an empty
#: kernel cache compiles, and that peak is not the corpus's), and how many files were
#: answered with status 2
_CORPUS_RUN = """
import contextlib, importlib.util, io, re, sys
from pathlib import Path
spec = importlib.util.spec_from_file_location("corpus", sys.argv[1])
corpus = importlib.util.module_from_spec(spec)
spec.loader.exec_module(corpus)
def status(key):
    text = Path("/proc/self/status").read_text()
    return int(re.search(key + r":\\s+(\\d+) kB", text).group(1)) / 1024
Path("/proc/self/clear_refs").write_text("5")  # the high-water mark from here on
base, answered = status("VmRSS"), 0
for n, (name, text, command, _) in enumerate(corpus.CASES + corpus.GENERATED):
    folder = Path(sys.argv[2]) / str(n)
    folder.mkdir()
    (folder / name).write_text(text)
    quiet = io.StringIO()
    with contextlib.redirect_stderr(quiet), contextlib.redirect_stdout(quiet):
        try:
            code = corpus.main(command.format(f=folder / name, d=folder).split())
        except SystemExit as stop:
            code = stop.code
    answered += code == 2
print(base, status("VmHWM"), answered)
"""


@pytest.mark.skipif(not Path("/proc/self/clear_refs").exists(), reason="needs Linux's /proc")
def test_the_whole_corpus_answers_within_500_mb(tmp_path):
    """One process answers every file in turn: the most resident memory it takes
    beyond what it held when the corpus began (the interpreter and fuzzyacc imported)
    is under 500 MB, so no file's answer took more (the unbounded expansions and sizes
    are refused before they allocate)."""
    proc = subprocess.run([sys.executable, "-c", _CORPUS_RUN, __file__, str(tmp_path)],
                          capture_output=True, text=True, timeout=900)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    base, peak, answered = proc.stdout.split()
    assert int(answered) == len(CASES) + len(GENERATED)
    assert float(peak) - float(base) < 500.0, (base, peak)
