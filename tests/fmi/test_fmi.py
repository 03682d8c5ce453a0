"""FMI: our ACC and car exported as FMUs, plant FMUs in our loop, the co-simulation
master, and a third-party plant under our ACC.

A pythonfmu FMU cannot be instantiated twice in one process (docs/fmi.md), and a test
process runs many tests: every run of an FMU here is a subprocess of its own."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

pytest.importorskip("pythonfmu")
fmpy_validation = pytest.importorskip("fmpy.validation")

HERE = Path(__file__).parent
PAPER = ("paper-fc-follow", "paper-fc-cutin", "paper-cc-accel", "paper-cc-decel")


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "fuzzyacc", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=600)  # fmt: skip


def _python(code: str, cwd) -> dict:
    """Run ``code`` in a fresh Python; its last printed line is JSON. It leaves without
    the interpreter's teardown, in which pythonfmu 0.7's wrapper crashed a process that
    had held two of its FMUs (docs/fmi.md)."""
    code = textwrap.dedent(code) + "\nimport os, sys\nsys.stdout.flush()\nos._exit(0)\n"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=cwd, timeout=600)  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    out = tmp_path_factory.mktemp("fmus")
    for args in (("controller", "--policy", "paper", "--out", "acc.fmu"),
                 ("controller", "--policy", "paper", "--lower-controller", "--out",
                  "acc-lower.fmu"),
                 ("vehicle", "--out", "car.fmu")):  # fmt: skip
        done = _cli("fmu", "export", *args, cwd=out)
        assert done.returncode == 0, done.stderr
        assert done.stdout.startswith("wrote ")
    return out


def test_exported_fmus_pass_fmpy_validation(fmus):
    for name in ("acc.fmu", "acc-lower.fmu", "car.fmu"):
        assert fmpy_validation.validate_fmu(str(fmus / name)) == []


def test_model_descriptions_carry_units_and_descriptions(fmus):
    from fmpy import read_model_description

    car = {v.name: v for v in read_model_description(str(fmus / "car.fmu")).modelVariables}
    assert car["speed"].unit == "m/s" and car["speed"].causality == "output"
    assert car["brake_pressure"].unit == "MPa" and car["brake_pressure"].causality == "input"
    assert car["engine_speed"].unit == "rpm"
    assert all(v.description for v in car.values())
    acc = {v.name: v for v in read_model_description(str(fmus / "acc.fmu")).modelVariables}
    assert acc["radar_range"].unit == "m" and float(acc["radar_range"].start) == -1.0
    assert acc["a_des"].unit == "m/s2" and acc["a_des"].causality == "output"
    assert acc["settings.floor_jerk"].causality == "parameter"  # a scalar setting


def test_our_acc_against_our_car_fmu_matches_the_native_loop(fmus):
    """(a) against (b): the paper's four tests, native and with the car as a plant FMU
    (our lower controller inside it, the communication step the control step)."""
    got = _python(f"""
        import json, numpy as np
        from dataclasses import replace
        from fuzzyacc.fmi import FmuPlantSpec
        from fuzzyacc.scenario.library import resolve
        from fuzzyacc.sim.closed_loop import simulate
        outs = ("speed", "acceleration", "position", "gear", "engine_speed", "converter_locked")
        spec = FmuPlantSpec("car.fmu", (("a_des", "a_des"), ("grade", "grade"),
                            ("adhesion", "adhesion")), tuple((o, o) for o in outs),
                            (("track_a_des", 1.0),), "initial_speed")
        spec.check()
        out = {{}}
        for name in {PAPER!r}:
            (sc, _), = resolve(name)
            a, b = simulate([sc]), simulate([replace(sc, plant_fmu=spec)])
            gap = np.abs(a.gap.values - b.gap.values)
            out[name] = [float(np.abs(a.speed - b.speed).max() * 3.6),
                         float(np.nanmax(gap)) if np.isfinite(gap).any() else 0.0, len(b)]
        print(json.dumps(out))
    """, fmus)  # fmt: skip
    for name, (dv_kmh, dgap, n) in got.items():
        assert n > 1000, name
        assert dv_kmh <= 0.1 and dgap <= 0.2, (name, dv_kmh, dgap)


BEND = ("curve-125m-slow-down",)


def _cosim(fmus, controller: str, step: float = 0.02, names=PAPER) -> dict:
    """(a) against (c) at communication ``step``: the largest differences in speed
    (km/h) and gap (m), compared at the native loop's control steps."""
    return _python(f"""
        import json, numpy as np
        from dataclasses import replace
        from fuzzyacc.fmi import cosimulate
        from fuzzyacc.scenario.library import resolve
        from fuzzyacc.sim.closed_loop import simulate
        out = {{}}
        for name in {tuple(names)!r}:
            (sc, _), = resolve(name)
            sc = replace(sc, policy="paper", time_gap=None)  # the FMUs' policy
            a = simulate([sc])
            c = cosimulate(sc, {controller!r}, "car.fmu", step={step!r})
            c = c.iloc[::round(0.02 / {step!r})]
            gap = np.abs(a.gap.values - c.gap.values)
            out[name] = [float(np.abs(a.speed.values - c.speed.values).max() * 3.6),
                         float(np.nanmax(gap)) if np.isfinite(gap).any() else 0.0]
        print(json.dumps(out))
    """, fmus)  # fmt: skip


def test_cosimulation_of_both_fmus(fmus):
    """(a) against (c): the ACC FMU and the car FMU under the master, on the paper's
    four tests and a bend the host slows for (the master gives the ACC the set speed the
    bend allows). With the lower controller in the car (the ACC FMU sends a_des) they
    agree as (b) does."""
    for name, (dv_kmh, dgap) in _cosim(fmus, "acc.fmu", names=PAPER + BEND).items():
        assert dv_kmh <= 0.1 and dgap <= 0.2, (name, dv_kmh, dgap)


def test_cosimulation_with_the_lower_controller_in_the_acc_fmu(fmus):
    """With the lower controller in the ACC FMU it runs at the communication step
    (50 Hz) instead of the plant's step (250 Hz), the pedals held over the step: the
    paper's four tests stay within (b)'s bounds, and at a communication step equal to
    the plant's step (the ACC still at 50 Hz) the difference all but vanishes, so the
    lower controller's rate is the whole of it."""
    coarse = _cosim(fmus, "acc-lower.fmu")
    for name, (dv_kmh, dgap) in coarse.items():
        assert dv_kmh <= 0.1 and dgap <= 0.2, (name, dv_kmh, dgap)
    assert max(dv for dv, _ in coarse.values()) > 0.01  # the rate does change the run
    ((dv_fine, _),) = _cosim(fmus, "acc-lower.fmu", 0.004, ("paper-cc-decel",)).values()
    assert dv_fine < coarse["paper-cc-decel"][0] / 100, (dv_fine, coarse["paper-cc-decel"])


def test_controller_fmu_override_and_set_speed(fmus):
    """The driver's override zeroes the command and reports cruise; on release the ACC
    re-engages afresh, its command starting again from zero."""
    got = _python("""
        import json
        from fuzzyacc.fmi import FmuPlantSpec, PlantFMU
        from fuzzyacc.fmi.cosim import _ACC_INPUTS, _ACC_OUTPUTS, _same
        spec = FmuPlantSpec("acc.fmu", _same(_ACC_INPUTS + ("driver_override",)),
                            _same(_ACC_OUTPUTS))
        closing = dict(radar_range=[20.0], range_rate=[-5.0], speed=[25.0], acceleration=[0.0],
                       set_speed=[30.0])
        with PlantFMU(spec) as acc:
            cruise = acc.step(0.02, radar_range=[-1.0], range_rate=[0.0], speed=[20.0],
                              acceleration=[0.0], set_speed=[30.0])
            braking = acc.step(0.02, **closing)
            overridden = acc.step(0.02, driver_override=[1.0], **closing)
            released = acc.step(0.02, driver_override=[0.0], **closing)
        print(json.dumps({k: {n: float(v[0]) for n, v in o.items()}
                          for k, o in (("cruise", cruise), ("braking", braking),
                                       ("overridden", overridden), ("released", released))}))
    """, fmus)  # fmt: skip
    assert got["cruise"]["mode"] == 0 and got["cruise"]["a_des"] > 0  # below the set speed
    assert got["braking"]["mode"] == 1 and got["braking"]["a_des"] < 0
    assert got["overridden"]["a_des"] == 0.0 and got["overridden"]["mode"] == 0
    assert got["released"]["mode"] == 1
    assert got["braking"]["a_des"] < got["released"]["a_des"] < 0


def test_controller_fmus_takeover_request_counts_the_road(fmus):
    """The request is the rule runs are scored by: closing at 8 m/s on a target 40 m
    ahead needs about 0.8 m/s², which a dry road gives (no request) and ice (a tenth of
    the tyres' friction: about 0.4 m/s²) or a steep downhill on snow does not; the
    ACC's authority alone (3.5 m/s²) would give no request on any of them."""
    got = _python("""
        import json
        from fuzzyacc.fmi import FmuPlantSpec, PlantFMU
        from fuzzyacc.fmi.cosim import _ACC_INPUTS, _ACC_OUTPUTS, _same
        outputs = _same(_ACC_OUTPUTS + ("takeover_request",))
        spec = FmuPlantSpec("acc.fmu", _same(_ACC_INPUTS), outputs)
        out = {}
        with PlantFMU(spec) as acc:  # one instance a process: the road changes under it
            for road, grade, adhesion in (("dry", 0.0, 1.0), ("ice", 0.0, 0.05),
                                          ("snow-downhill", -0.12, 0.2)):
                for _ in range(3):
                    o = acc.step(0.02, radar_range=[40.0], range_rate=[-8.0], speed=[25.0],
                                 acceleration=[0.0], set_speed=[30.0], grade=[grade],
                                 adhesion=[adhesion])
                out[road] = float(o["takeover_request"][0])
        print(json.dumps(out))
    """, fmus)  # fmt: skip
    assert got == {"dry": 0.0, "ice": 1.0, "snow-downhill": 1.0}


@pytest.fixture(scope="module")
def lag_fmu(tmp_path_factory):
    out = tmp_path_factory.mktemp("lag")
    done = subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f",
                           str(HERE / "lag_plant.py"), "-d", str(out)],
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return out / "LagCar.fmu"


def _scenario(folder: Path, fmu: Path, inputs: str = "{a_des: a_cmd}") -> Path:
    path = folder / "lag-follow.yaml"
    path.write_text(textwrap.dedent(f"""
        duration_s: 90
        host:
          speed_kmh: 90
          set_speed_kmh: 110
          policy: constant-time-gap
          vehicle:
            fmu: {fmu.name}
            inputs: {inputs}
            outputs: {{speed: v, acceleration: a, position: x}}
            start_speed: v0
            parameters: {{tau: 0.4}}
        lead: {{gap_m: 40, speed_kmh: 72}}
    """))  # fmt: skip
    return path


def test_third_party_plant_under_our_acc_reaches_the_closed_form_steady_state(lag_fmu):
    """A plant FMU that is not ours (a first-order lag) through the scenario mapping:
    behind a lead at a constant 72 km/h the host settles at the lead's speed and at the
    policy's distance, d0 + h v, the closed-form steady state of the spacing loop."""
    from fuzzyacc.control.settings import shipped_settings

    scenario = _scenario(lag_fmu.parent, lag_fmu)
    done = _cli("run", str(scenario), "--json", "m.jsonl", cwd=lag_fmu.parent)
    assert done.returncode == 0, done.stderr
    metrics = json.loads((lag_fmu.parent / "m.jsonl").read_text().splitlines()[0])
    policy = shipped_settings().safe_distance["constant-time-gap"]
    v_lead = 20.0
    expected_gap = policy.standstill_gap + policy.time_gap * v_lead
    assert metrics["collision"] is False
    assert abs(metrics["final_speed_kmh"] - 72.0) < 0.2
    assert abs(metrics["final_gap_m"] - expected_gap) < 0.5, (metrics["final_gap_m"], expected_gap)
    assert metrics["min_gap_m"] < 40  # it closed in from 40 m to its distance


def test_a_plant_fmus_run_ends_at_contact_too(lag_fmu, tmp_path):
    """Into a stopped car 25 m ahead from 100 km/h: the record holds from the contact on
    (gap 0, speed and position as they were), as the compiled loop's does."""
    import shutil

    import pandas as pd

    shutil.copy(lag_fmu, tmp_path / lag_fmu.name)
    text = _scenario(tmp_path, lag_fmu).read_text()
    text = text.replace("duration_s: 90", "duration_s: 15").replace(
        "speed_kmh: 90", "speed_kmh: 100"
    )
    path = tmp_path / "lag-crash.yaml"
    path.write_text(text.replace("{gap_m: 40, speed_kmh: 72}", "{gap_m: 25, speed_kmh: 0}"))
    done = _cli("run", str(path), "--trace", "series", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    run = pd.read_csv(tmp_path / "series" / "runs.csv")
    assert run.gap.min() == 0.0
    k = int((run.gap <= 0.0).to_numpy().argmax())
    after = run.iloc[k:]
    assert len(after) > 100 and after.t.iloc[0] < 5.0
    for channel in ("gap", "speed", "position", "a_des"):
        assert after[channel].nunique() == 1, channel


def test_a_mapping_that_does_not_fit_the_fmu_is_one_line_naming_the_field(lag_fmu, tmp_path):
    import shutil

    shutil.copy(lag_fmu, tmp_path / lag_fmu.name)
    scenario = _scenario(tmp_path, lag_fmu, "{a_des: accel_command}")
    done = _cli("run", str(scenario))
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert "lag-follow.yaml" in lines[0] and "host.vehicle.inputs.a_des" in lines[0]
    assert "'accel_command' is not an input of LagCar.fmu (a_cmd)" in lines[0]
    assert "Traceback" not in done.stderr


def test_export_refuses_an_output_that_is_no_fmu(tmp_path):
    done = _cli("fmu", "export", "vehicle", "--out", str(tmp_path / "car.zip"))
    assert done.returncode == 2
    assert done.stderr.strip() == f"fuzzyacc: error: --out: {tmp_path / 'car.zip'} must end in .fmu"
    assert not any(tmp_path.iterdir())


def test_fmu_plant_spec_checks_causality(lag_fmu):
    from fuzzyacc.errors import FuzzyaccError
    from fuzzyacc.vehicle.fmu import FmuPlantSpec

    ok = FmuPlantSpec(str(lag_fmu), (("a_des", "a_cmd"),), (("speed", "v"),))
    ok.check()
    with pytest.raises(FuzzyaccError, match=r"outputs\.speed: 'a_cmd' is not an output"):
        FmuPlantSpec(str(lag_fmu), (("a_des", "a_cmd"),), (("speed", "a_cmd"),)).check()
    with pytest.raises(FuzzyaccError, match=r"outputs\.gear: required with throttle"):
        FmuPlantSpec(str(lag_fmu), (("throttle", "a_cmd"),), (("speed", "v"),)).check()
