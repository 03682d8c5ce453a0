"""Build our ACC and our car as FMI 2.0 co-simulation FMUs (pythonfmu).

Each FMU holds a two-line script subclassing :mod:`.slaves`' model, ``fmu.yaml`` with the
export's choices, and the files it needs: the controller's settings merged over the
shipped ones (``settings.yaml``, with any engine files it names), the vehicle file where
it is not a built-in one. The model itself is fuzzyacc's own code, imported in the
importing tool's Python: that Python needs ``pip install 'fuzzyacc[fmi]'``.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import yaml

from ..atomic import atomic_path
from ..control.settings import DEFAULT_PROFILE, PROFILES, load_settings
from ..errors import FuzzyaccError, require
from ..vehicle import DEFAULT_DT, load_vehicle

CONTROLLER_MODEL = "FuzzyaccACC"
VEHICLE_MODEL = "FuzzyaccCar"
_SCRIPT = '''"""fuzzyacc {what} (built by fuzzyacc fmu export)."""
from fuzzyacc.fmi.slaves import {base}


class {model}({base}):
    """The model is fuzzyacc's {base}; this FMU's choices are in fmu.yaml."""
'''


def _plain(x):
    """Settings as YAML takes them: tuples as lists."""
    if isinstance(x, dict):
        return {k: _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    return x


def _build(out, model: str, base: str, what: str, config: dict, files: dict) -> Path:
    """Write the script, ``fmu.yaml`` and ``files`` (name in the FMU: source path) to a
    folder and build ``out`` from it."""
    require("pythonfmu", "fmi", "FMU export")
    from pythonfmu.builder import FmuBuilder

    out = Path(out)
    if out.suffix != ".fmu":
        raise FuzzyaccError(f"--out: {out} must end in .fmu")
    with tempfile.TemporaryDirectory(prefix="fuzzyacc-fmu-") as tmp:
        tmp = Path(tmp)
        script = tmp / f"{model}.py"
        script.write_text(_SCRIPT.format(what=what, base=base, model=model), encoding="utf-8")
        (tmp / "fmu.yaml").write_text(yaml.safe_dump(config, sort_keys=False), encoding="utf-8")
        for name, source in files.items():
            if isinstance(source, Path):
                shutil.copyfile(source, tmp / name)
            else:
                (tmp / name).write_text(source, encoding="utf-8")
        extra = [tmp / "fmu.yaml", *(tmp / n for n in files)]
        built = tmp / "build" / out.name
        FmuBuilder.build_FMU(script, dest=built, project_files=extra)
        with atomic_path(out) as part:  # whole or not at all, across file systems too
            shutil.copyfile(built, part)
    return out


def _vehicle_files(vehicle: str) -> tuple[str, dict]:
    """The vehicle as the FMU names it, and the file to carry (none for a built-in)."""
    load_vehicle(vehicle)  # raises, naming the file, before anything is built
    if Path(vehicle).is_file():
        return "vehicle.yaml", {"vehicle.yaml": Path(vehicle)}
    return vehicle, {}


def export_controller(out, settings=None, controller: str = "fuzzy-pid",
                      profile: str = DEFAULT_PROFILE, policy: str = "constant-time-gap",
                      control_step: float = 0.02, lower_controller: bool = False,
                      vehicle: str = "c-class-hatchback",
                      set_speed: float = 25.0) -> Path:  # fmt: skip
    """Our ACC as an FMU at ``out`` (``.fmu``): ``settings`` a settings file (merged over
    the shipped ones, as ``--settings``), ``controller`` fuzzy-pid or pid, the saturation
    ``profile`` and safe-distance ``policy``, ``control_step`` (s); with
    ``lower_controller`` it also outputs throttle and brake pressure for ``vehicle``
    (the inverse model of that car). ``set_speed`` (m/s) is the input's start value."""
    if controller not in ("fuzzy-pid", "pid"):
        raise FuzzyaccError(f"--controller: {controller!r}: an FMU holds fuzzy-pid or pid")
    if profile not in PROFILES:
        raise FuzzyaccError(f"--profile: {profile!r}: one of {', '.join(PROFILES)}")
    s = load_settings(settings)
    if policy not in s.safe_distance:
        raise FuzzyaccError(f"--policy: {policy!r}: one of {', '.join(s.safe_distance)}")
    if not control_step > 0:
        raise FuzzyaccError(f"control_step: must be > 0 s, got {control_step}")
    data = _plain(s.model_dump(exclude={"source"}))
    files: dict = {}
    for which in ("cruise", "following"):
        engine = Path(s.engine_path(which)) if s.engine_path(which) else None
        if engine is not None:
            name = f"{which}-engine{engine.suffix.lower()}"
            data[which]["engine"] = name
            files[name] = engine
    files["settings.yaml"] = yaml.safe_dump(data, sort_keys=False)
    car, car_files = _vehicle_files(vehicle)
    config = {"controller": controller, "profile": profile, "policy": policy,
              "control_step": float(control_step), "lower_controller": bool(lower_controller),
              "vehicle": car, "set_speed": float(set_speed)}  # fmt: skip
    return _build(out, CONTROLLER_MODEL, "ControllerSlave", "ACC", config, files | car_files)


def export_vehicle(out, vehicle: str = "c-class-hatchback", initial_speed: float = 0.0,
                   settle_time: float = 5.0, track_a_des: bool = False) -> Path:  # fmt: skip
    """Our car as an FMU at ``out`` (``.fmu``): ``vehicle`` a built-in name or a vehicle
    file; start values of its parameters ``initial_speed`` (m/s), ``settle_time`` (s)
    and ``track_a_des`` (our lower controller inside, following the ``a_des`` input)."""
    if not (initial_speed >= 0 and settle_time >= 0):
        raise FuzzyaccError("initial_speed and settle_time must be >= 0")
    car, files = _vehicle_files(vehicle)
    config = {"vehicle": car, "initial_speed": float(initial_speed),
              "settle_time": float(settle_time), "plant_step": DEFAULT_DT,
              "track_a_des": bool(track_a_des)}  # fmt: skip
    return _build(out, VEHICLE_MODEL, "VehicleSlave", "car", config, files)
