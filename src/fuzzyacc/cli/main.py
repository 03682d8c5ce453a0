"""Command line: ``fuzzyacc COMMAND ...``.

Errors in what the user supplied (files, values) print one line and exit with status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .atomic import atomic_path, write_text
from .control.settings import POLICIES as SAFE_DISTANCE_POLICIES
from .errors import FuzzyaccError
from .fuzzy.io import builtin_engine, load_engine, save_engine
from .fuzzy.surface import control_surface
from .report.html import cell
from .units import kmh_to_ms, ms_to_kmh


class UserError(Exception):
    """A problem with the user's input: reported in one line, exit status 2."""


def _engine(spec: str, resolution=None):
    path = Path(spec)
    if path.suffix.lower() in (".yaml", ".yml", ".fll", ".fis") or path.exists():
        return load_engine(path, resolution=resolution)
    return builtin_engine(spec)


def _resolution(text: str | None):
    if text is None or text in ("exact", "file"):
        return None if text in (None, "exact") else "file"
    try:
        value = int(text)
    except ValueError:
        raise UserError(
            f"--resolution: expected 'exact', 'file' or a whole number, got '{text}'"
        ) from None
    if value < 1:
        raise UserError(f"--resolution: must be >= 1, got {value}")
    return value


def _save(fig, path: Path, dpi: int = 110) -> None:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi)


def _write_surface(engine, out_dir: Path, points: int) -> Path:
    from .report.surface import plot_surface

    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / f"surface_{engine.name}.png"
    surface = control_surface(engine, points=points)
    _save(plot_surface(surface, title=f"{engine.name}: control surface"), target, dpi=120)
    return target


def _print_grid(engine, points: int = 7) -> None:
    surface = control_surface(engine, points=points)
    for name, z in surface.z.items():
        print(f"\n{name}  (rows {surface.y_name}, columns {surface.x_name})")
        print("        " + "".join(f"{v:8.2f}" for v in surface.x))
        for yv, row in zip(surface.y, z):
            print(f"{yv:8.2f}" + "".join(f"{v:8.3f}" for v in row))


def cmd_demo(args) -> None:
    engine = builtin_engine("fc-paper")
    print(f"{engine.name}: {engine.description}")
    print("Gain surface at the term peaks (normalised units, exact centroid):")
    _print_grid(engine)
    path = _write_surface(engine, Path(args.out), args.points)
    print(f"\nwrote {path}")


def cmd_surface(args) -> None:
    engine = _engine(args.engine, _resolution(args.resolution))
    _print_grid(engine, args.grid)
    if args.out:
        print(f"\nwrote {_write_surface(engine, Path(args.out), args.points)}")


def cmd_eval(args) -> None:
    engine = _engine(args.engine, _resolution(args.resolution))
    values = {}
    for item in args.input:
        name, sep, value = item.partition("=")
        if not sep:
            raise UserError(f"--input: expected NAME=VALUE, got '{item}'")
        try:
            values[name] = float(value)
        except ValueError:
            raise UserError(f"--input {name}: '{value}' is not a number") from None
    out = engine.evaluate(values)
    for name, value in out.items():
        print(f"{name} = {float(np.asarray(value)):.10g}")


def cmd_convert(args) -> None:
    engine = _engine(args.source, _resolution(args.resolution))
    target = Path(args.target)
    save_engine(engine, target)
    print(f"wrote {target}")


def cmd_vehicle(args) -> None:
    from .report import vehicle as plots
    from .vehicle import Vehicle, load_vehicle
    from .vehicle.figures import full_throttle, measure
    from .vehicle.tracking import tracking_grid

    car = Vehicle(load_vehicle(args.vehicle))
    print(f"vehicle: {car.params.name}")
    figures = measure(car)
    width = max(len(r[0]) for r in figures.table())
    for name, ours, theirs in figures.table():
        print(f"  {name:<{width}}  {ours:>16}   ({theirs})")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    _save(plots.tractive_force(car), out / "vehicle_tractive_force.png")
    _save(plots.shift_map(car), out / "vehicle_shift_map.png")
    _save(plots.engine_map(car), out / "vehicle_engine_map.png")
    _save(
        plots.full_throttle_run(full_throttle(car, duration=40.0)),
        out / "vehicle_full_throttle.png",
    )
    if not args.no_tracking:
        result = tracking_grid(car)
        frame = result.frame()
        print(
            f"  tracking: {frame.rms.notna().sum()} of {len(frame)} cases scored, "
            f"worst RMS {frame.rms.max():.3f} m/s² (shift transients left out: "
            f"{frame.shift_excluded_s.sum():.1f} s; beyond full throttle: "
            f"{frame.infeasible_s.sum():.1f} s)"
        )
        _save(plots.tracking(result), out / "vehicle_tracking.png")
    print(f"wrote figures to {out}/")


def _text_table(frame) -> str:
    """A DataFrame as the terminal shows it: every cell through
    :func:`~.report.html.cell` (None and NaN as '-')."""
    return frame.astype(object).map(cell).to_string(index=False)


def _markdown(frame) -> str:
    head = "| " + " | ".join(frame.columns) + " |"
    rule = "|" + "|".join("---" for _ in frame.columns) + "|"
    rows = ["| " + " | ".join(cell(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join([head, rule, *rows]) + "\n"


def _json_lines(rows) -> str:
    import json

    def clean(v):
        if isinstance(v, float) and not np.isfinite(v):
            return None
        return bool(v) if isinstance(v, np.bool_) else v

    return "".join(json.dumps({k: clean(v) for k, v in row.items()}) + "\n" for row in rows)


def cmd_run(args) -> None:
    import pandas as pd

    from .control.saturation import load_profiles
    from .control.settings import load_settings
    from .metrics.reference import figures, reference_table
    from .report.run import run_figure
    from .scenario.library import resolve
    from .sim.closed_loop import simulate

    cases = resolve(args.scenario)  # every file is checked before anything is written
    settings = load_settings(args.settings)
    profiles = load_profiles(settings)
    runs = simulate(
        [s for s, _ in cases],
        profile=args.profile,
        controller=args.controller,
        settings=settings,
    )
    rows, computed = [], {}
    for scenario, _ in cases:
        got = figures(runs[runs["scenario"] == scenario.name], scenario.set_speed)
        computed[scenario.name] = got
        rows.append(
            {
                "scenario": scenario.name,
                "controller": args.controller,
                "profile": scenario.profile or args.profile,
                **got,
            }
        )
    metrics = pd.DataFrame(rows)
    shown = [
        "scenario",
        "peak_speed_kmh",
        "min_speed_kmh",
        "final_speed_kmh",
        "time_to_target_s",
        "max_accel",
        "min_accel",
        "min_gap_m",
        "min_time_gap_s",
        "collision",
    ]
    print(f"controller {args.controller}, saturation profile {args.profile}")
    print(_text_table(metrics[shown]))
    table = reference_table(runs, cases, computed)
    if len(table):
        print(
            f"\npublished figures beside ours ({table.within.sum()} of {len(table)} within "
            "1.5 km/h for speeds, 15 % otherwise):"
        )
        print(_text_table(table))
    if args.json:
        write_text(Path(args.json), _json_lines(rows))
        print(f"\nwrote {args.json}")
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        for scenario, ref in cases:
            stem = f"fig{ref.figure}-{scenario.name}" if ref and ref.figure else scenario.name
            title = scenario.name + (
                f" (the paper's Figure {ref.figure})" if ref and ref.figure else ""
            )
            frame = runs[runs["scenario"] == scenario.name]
            ran = scenario.profile or args.profile
            fig = run_figure(frame, scenario, f"{title}: {args.controller}, {ran}", profiles[ran])
            _save(fig, out / f"{stem}.png")
        write_text(out / "metrics.csv", metrics.to_csv(index=False))
        if len(table):
            write_text(out / "reference.csv", table.to_csv(index=False))
            write_text(out / "reference.md", _markdown(table))
        if args.trace:
            write_text(out / "trace.csv", runs.to_csv(index=False))
        print(f"wrote figures and tables to {out}/")


def _trace_options(args) -> dict:
    keys = ("time", "speed", "position", "speed_unit", "time_unit")
    return {k: getattr(args, k) for k in keys if getattr(args, k) is not None}


def _run_options(args) -> dict:
    from .control.settings import load_settings

    return {
        "profile": args.profile,
        "controller": args.controller,
        "settings": load_settings(args.settings),
    }


def _set_speed(args):
    if args.set_speed is None:
        return None
    if not args.set_speed > 0:
        raise UserError(f"--set-speed: must be > 0 km/h, got {args.set_speed:g}")
    return float(kmh_to_ms(args.set_speed))


def cmd_replay(args) -> None:
    from .metrics.replay import replay
    from .scenario.recorded import resolve_traces

    traces = resolve_traces(args.trace, **_trace_options(args))
    results = replay(traces, _set_speed(args), args.policy, **_run_options(args))
    rows = []
    for r in results:
        ours, rec = r.ours, r.recorded
        print(
            f"{r.trace.name}: ours min gap {cell(ours['min_gap_m'])} m, min time gap "
            f"{cell(ours['min_time_gap_s'])} s, collision {cell(ours['collision'])}"
            + (
                f"; recorded min gap {cell(rec['min_gap_m'])} m, min time gap "
                f"{cell(rec['min_time_gap_s'])} s"
                if rec
                else "; no recorded follower"
            )
        )
        rows.append(
            {
                "trace": r.trace.name,
                "controller": args.controller,
                "profile": args.profile,
                "policy": args.policy,
                "set_speed_kmh": float(ms_to_kmh(r.scenario.set_speed)),
                "duration_s": r.trace.duration,
                "ours": ours,
                "recorded": rec,
            }
        )
    if args.json:
        write_text(Path(args.json), _json_lines(rows))
        print(f"wrote {args.json}")
    if args.report:
        from .report.replay import replay_report

        heading = f"controller {args.controller}, saturation profile {args.profile}"
        write_text(Path(args.report), replay_report(results, heading))
        print(f"wrote {args.report}")


def _progress(total_label: str, unit: str | None = None):
    """A progress callback: a rich bar in a terminal, nothing in CI or when piped;
    ``unit`` adds the rate (``unit``/s)."""
    import os

    if not sys.stderr.isatty() or os.environ.get("CI"):
        return None, None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn
    from rich.text import Text

    columns = ["[progress.description]{task.description}", BarColumn(), MofNCompleteColumn()]
    if unit is not None:

        class Rate(TimeRemainingColumn):
            def render(self, task):
                return Text(f"{task.speed:,.0f} {unit}/s" if task.speed else f"- {unit}/s")

        columns.append(Rate())
    bar = Progress(*columns, TimeRemainingColumn(), transient=True)
    task = bar.add_task(total_label, total=None)
    bar.start()
    return bar, lambda done, total: bar.update(task, completed=done, total=total)


SUITE_SHOWN = ("scenario", "beyond_authority", "safety_pass", "iso_pass", "collision_s",
               "takeover_request_s", "min_gap_m", "min_time_gap_s", "min_decel_2s")  # fmt: skip


def cmd_suite(args) -> None:
    import pandas as pd

    from .control.settings import load_settings
    from .metrics.suite import run_suite
    from .scenario.library import resolve

    if args.seed is not None and args.seed < 0:
        raise UserError(f"--seed: must be >= 0, got {args.seed}")
    cases = resolve(args.suite, seed=args.seed)  # every file is checked first
    settings = load_settings(args.settings)
    bar, progress = _progress(f"suite {args.suite}")
    try:
        runs, rows = run_suite([s for s, _ in cases], args.profile, args.controller, settings,
                               progress)  # fmt: skip
    finally:
        if bar is not None:
            bar.stop()
    for r in rows:
        r["controller"] = args.controller
    table = pd.DataFrame(rows)
    print(f"controller {args.controller}, default profile {args.profile}")
    print(_text_table(table[list(SUITE_SHOWN)]))
    safe, iso = int(table.safety_pass.sum()), int(table.iso_pass.sum())
    print(f"\n{safe} of {len(rows)} pass the safety check, {iso} of {len(rows)} the ISO checks")
    if args.json:
        write_text(Path(args.json), _json_lines(rows))
        print(f"wrote {args.json}")
    if args.report:
        from .report.suite import suite_report

        heading = (f"suite {args.suite}: {len(rows)} scenarios, controller {args.controller}, "
                   f"default profile {args.profile}")  # fmt: skip
        page = suite_report(f"fuzzyacc suite {args.suite}", heading, cases, runs, rows, settings)
        write_text(Path(args.report), page)
        print(f"wrote {args.report}")


def _controller_list(text: str) -> list[str]:
    from .control.registry import names as registered
    from .control.registry import unknown

    names = [c.strip() for c in text.split(",") if c.strip()]
    for c in names:
        if c not in registered():
            raise UserError(unknown(c, "--controllers"))
    if not names or len(set(names)) != len(names):
        raise UserError(f"--controllers: a comma-separated list of distinct names, got {text!r}")
    return names


def cmd_compare(args) -> None:
    from .control.settings import load_settings
    from .metrics.controllers import compare_controllers, totals
    from .scenario.library import resolve

    controllers = _controller_list(args.controllers)
    settings = load_settings(args.settings)
    if args.seed is not None and args.seed < 0:
        raise UserError(f"--seed: must be >= 0, got {args.seed}")
    cases = resolve(args.suite, seed=args.seed)  # every file is checked first
    scenarios = [s for s, _ in cases]
    bar, progress = _progress(f"compare on {args.suite}")
    try:
        runs, table = compare_controllers(scenarios, controllers, args.profile, settings,
                                          progress)  # fmt: skip
    finally:
        if bar is not None:
            bar.stop()
    summary = totals(table)
    print(f"suite {args.suite}: {len(scenarios)} scenarios, default profile {args.profile}")
    print(_text_table(summary))
    if args.json:
        write_text(Path(args.json), _json_lines(table.to_dict("records")))
        print(f"wrote {args.json}")
    if args.report:
        from .report.compare import compare_report

        heading = (f"suite {args.suite}: {len(scenarios)} scenarios, controllers "
                   f"{', '.join(controllers)}, default profile {args.profile}; the same car, "
                   "lower controller and plant for all")  # fmt: skip
        page = compare_report(f"fuzzyacc compare on {args.suite}", heading, scenarios, runs,
                              table)  # fmt: skip
        write_text(Path(args.report), page)
        print(f"wrote {args.report}")


def _sweep_client(args):
    """A Dask client for --scheduler ADDRESS or --workers N, or None (this process)."""
    if args.scheduler and args.workers:
        raise UserError("--scheduler and --workers: give one or the other")
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers: must be >= 1, got {args.workers}")
    if not (args.scheduler or args.workers):
        return None
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        try:
            return Client(args.scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as err:
            raise UserError(f"--scheduler: cannot reach {args.scheduler}: {err}") from None
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, dashboard_address=None)
    return Client(cluster)


def cmd_sweep(args) -> None:
    from .metrics.sweep import failures
    from .runner import run_sweep, save_worst
    from .scenario.sweep import load_sweep

    sweep = load_sweep(args.file)  # every sample's ends are checked first
    out = Path(args.out)
    if out.suffix.lower() != ".parquet":
        raise UserError(f"--out: a .parquet file, got {args.out!r}")
    client = _sweep_client(args)
    bar, update = _progress(f"sweep {Path(args.file).name}", unit="samples")
    try:
        table = run_sweep(sweep, out, resume=args.resume, client=client, progress=update)
    finally:
        if bar is not None:
            bar.stop()
        if client is not None:
            client.close()
    summary = failures(table)
    worst = save_worst(sweep, table, out.with_name(out.stem + ".worst"))
    spec = sweep.spec
    print(f"sweep {args.file}: {summary['samples']} samples ({len(sweep.parameters)} "
          f"parameters), controller {spec.controller}, profile {spec.profile}")  # fmt: skip
    for key, value in summary.items():
        if key != "samples":
            print(f"  {key}: {value}")
    print(f"wrote {out}")
    if worst:
        w = sweep.spec.worst
        print(f"wrote the {len(worst)} worst by {w.metric} to {worst[0].parent}/")


FREQUENCIES_HZ = (0.01, 0.02, 0.04, 0.07, 0.1, 0.2, 0.4)


def cmd_platoon(args) -> None:
    from .metrics.replay import platoon
    from .report.replay import verdict
    from .scenario.recorded import resolve_platoon

    if not 1 <= args.cars <= 50:
        raise UserError(f"--cars: must be 1 to 50, got {args.cars}")
    trace = resolve_platoon(args.trace, **_trace_options(args))
    options = _run_options(args)
    result = platoon(trace, args.cars, _set_speed(args), args.policy, **options)
    print(verdict(result))
    for who in ("ours", "recorded"):
        if result[who] is not None:
            print(
                f"{who}: L2 ratios {_ratios(result[who]['l2_ratio'])}, peak ratios "
                f"{_ratios(result[who]['peak_ratio'])}"
            )
    response = None
    if not args.no_frequency:
        from .metrics.string import frequency_response

        compared = tuple(dict.fromkeys(("fuzzy-pid", "pid", options.pop("controller"))))
        response = frequency_response(FREQUENCIES_HZ, args.cars, compared, args.policy, **options)
    if args.json:
        write_text(Path(args.json), _json_lines([_platoon_json(args, trace, result, response)]))
        print(f"wrote {args.json}")
    if args.report:
        from .report.replay import platoon_report

        heading = (
            f"{args.cars} of our cars ({args.controller}, profile {args.profile}, policy "
            f"{args.policy}) behind the recorded head of {trace.name}"
        )
        write_text(Path(args.report), platoon_report(result, trace, heading, response))
        print(f"wrote {args.report}")


def _ratios(values) -> str:
    return ", ".join(f"{v:.2f}" for v in values) or "-"


def _platoon_json(args, trace, result, response) -> dict:
    from .metrics.string import damps

    rec = result["recorded"]
    out = {
        "trace": trace.name,
        "cars": args.cars,
        "controller": args.controller,
        "profile": args.profile,
        "policy": args.policy,
        "ours_l2_ratio": result["ours"]["l2_ratio"],
        "ours_peak_ratio": result["ours"]["peak_ratio"],
        "recorded_l2_ratio": rec["l2_ratio"] if rec else None,
        "recorded_peak_ratio": rec["peak_ratio"] if rec else None,
        "ours_damps": damps(result["ours"]),
        "recorded_damps": damps(rec) if rec else None,
        "collision": any(r["collision"] for r in result["ours_runs"]),
        "ours": result["ours"],
        "recorded": rec,
        "ours_runs": result["ours_runs"],
        "recorded_cars": list(trace.cars[1 : len(result["recorded_runs"]) + 1]),
        "recorded_runs": result["recorded_runs"],
    }
    if response is not None:
        out["frequency_response"] = response.to_dict(orient="records")
    return out


def cmd_fmu_export(args) -> None:
    from .fmi.export import export_controller, export_vehicle

    if args.what == "controller":
        path = export_controller(args.out, args.settings, args.controller, args.profile,
                                 args.policy, 1.0 / args.control_rate_hz, args.lower_controller,
                                 args.vehicle)  # fmt: skip
    else:
        speed = float(kmh_to_ms(args.initial_speed_kmh))
        path = export_vehicle(args.out, args.vehicle, speed, args.settle_s, args.track_a_des)
    print(f"wrote {path}")


def _fmu_arguments(sub) -> None:
    f = sub.add_parser("fmu", help="FMI 2.0 co-simulation FMUs of our ACC and car")
    fs = f.add_subparsers(dest="fmu_command", required=True)
    e = fs.add_parser("export", help="export the ACC (controller) or the car (vehicle) as an FMU")
    e.add_argument("what", choices=("controller", "vehicle"))
    e.add_argument("--out", required=True, help="the FMU to write (.fmu)")
    e.add_argument("--vehicle", default="c-class-hatchback",
                   help="vehicle file or built-in name: the car, or the lower controller's "
                   "model of it (default: c-class-hatchback)")  # fmt: skip
    g = e.add_argument_group("controller")
    g.add_argument("--settings", help="controller settings file merged over the shipped ones")
    g.add_argument("--controller", default="fuzzy-pid", choices=("fuzzy-pid", "pid"))
    g.add_argument("--profile", default="paper", choices=("paper", "iso15622"),
                   help="saturation profile (default: paper)")  # fmt: skip
    g.add_argument("--policy", default="constant-time-gap", choices=SAFE_DISTANCE_POLICIES,
                   help="safe-distance policy (default: constant-time-gap)")  # fmt: skip
    g.add_argument("--control-rate-hz", type=float, default=50.0,
                   help="the controller's rate (default: 50)")  # fmt: skip
    g.add_argument("--lower-controller", action="store_true",
                   help="also output throttle and brake pressure (lower controller)")  # fmt: skip
    c = e.add_argument_group("vehicle")
    c.add_argument("--initial-speed-kmh", type=float, default=0.0,
                   help="start value of the initial_speed parameter (default: 0)")  # fmt: skip
    c.add_argument("--settle-s", type=float, default=5.0,
                   help="time the powertrain settles at the start speed (default: 5)")  # fmt: skip
    c.add_argument("--track-a-des", action="store_true",
                   help="our lower controller inside: the car follows its a_des input")  # fmt: skip
    e.set_defaults(func=cmd_fmu_export)


def _controller_arguments(p, profile: str = "paper") -> None:
    p.add_argument(
        "--profile",
        default=profile,
        choices=("paper", "iso15622"),
        help=f"saturation profile (default: {profile}; a scenario's own comes first)",
    )
    from .control.registry import names

    p.add_argument(
        "--controller",
        default="fuzzy-pid",
        choices=names(),
        help="fuzzy-pid (default), the fixed-gain pid baseline, or a peer (docs/peers.md)",
    )
    p.add_argument("--settings", help="controller settings file merged over the shipped ones")


def _recorded_arguments(p) -> None:
    p.add_argument("--json", help="write the results as JSON Lines")
    p.add_argument("--report", help="write an HTML report (self-contained)")
    _controller_arguments(p)
    p.add_argument(
        "--policy",
        default="constant-time-gap",
        choices=SAFE_DISTANCE_POLICIES,
        help="safe-distance policy (default: constant-time-gap)",
    )
    p.add_argument(
        "--set-speed",
        type=float,
        metavar="KMH",
        help="set speed in km/h (default: the leader's fastest + 10, rounded up)",
    )
    p.add_argument("--time", help="csv traces: the time column (guessed by default)")
    p.add_argument("--speed", help="csv traces: the lead's speed column")
    p.add_argument("--position", help="csv traces: the lead's position column (m)")
    p.add_argument(
        "--speed-unit",
        choices=("m/s", "km/h", "mph"),
        help="csv traces: speed unit (default: from the column name, else m/s)",
    )
    p.add_argument("--time-unit", choices=("s", "ms"), help="csv traces: time unit (default s)")


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fuzzyacc", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    d = sub.add_parser("demo", help="print the paper's FC gain surface and plot it")
    d.add_argument("--out", default="out", help="folder for figures (default: out)")
    d.add_argument("--points", type=int, default=61, help="grid points per axis of the plot")
    d.set_defaults(func=cmd_demo)
    v = sub.add_parser("vehicle", help="print a vehicle's sanity figures and plot its maps")
    v.add_argument(
        "vehicle",
        nargs="?",
        default="c-class-hatchback",
        help="vehicle file or built-in name (default: c-class-hatchback)",
    )
    v.add_argument("--out", default="out", help="folder for figures (default: out)")
    v.add_argument("--no-tracking", action="store_true", help="skip the tracking grid")
    v.set_defaults(func=cmd_vehicle)
    r = sub.add_parser("run", help="run scenarios in closed loop; metrics, figures, tables")
    r.add_argument("scenario", help="built-in scenario, group (paper) or scenario file")
    r.add_argument("--json", help="write the metrics as JSON Lines, one object per scenario")
    r.add_argument("--out", help="folder for figures and tables")
    _controller_arguments(r)
    r.add_argument("--trace", action="store_true", help="also write the time series (--out)")
    r.set_defaults(func=cmd_run)
    su = sub.add_parser("suite", help="run a suite of scenarios; safety and ISO checks, report")
    su.add_argument("suite", help="suite name (standard), group (paper) or folder of files")
    su.add_argument("--json", help="write the figures as JSON Lines, one object per scenario")
    su.add_argument("--report", help="write an HTML report (self-contained)")
    _controller_arguments(su, profile="iso15622")
    su.add_argument("--seed", type=int, help="seed for the files' ranges (default: each file's)")
    su.set_defaults(func=cmd_suite)
    cp = sub.add_parser("compare", help="controllers side by side on a suite: tables, report")
    cp.add_argument(
        "--suite",
        default="standard",
        help="suite name (default: standard), group (paper) or folder of files",
    )
    from .control.registry import names

    every = ",".join(names())
    cp.add_argument("--controllers", default=every, help=f"comma-separated (default: {every})")
    cp.add_argument("--json", help="write JSON Lines, one object per scenario and controller")
    cp.add_argument("--report", help="write an HTML report (self-contained)")
    cp.add_argument(
        "--profile",
        default="iso15622",
        choices=("paper", "iso15622"),
        help="saturation profile (default: iso15622; a scenario's own comes first)",
    )
    cp.add_argument("--settings", help="controller settings file merged over the shipped ones")
    cp.add_argument("--seed", type=int, help="seed for the files' ranges (default: each file's)")
    cp.set_defaults(func=cmd_compare)
    sw = sub.add_parser("sweep", help="run a sweep file: samples on the batch axis, Parquet")
    sw.add_argument("file", help="sweep file (YAML): base scenario, parameters, samples")
    sw.add_argument("--out", required=True, help="results file (.parquet), one row per sample")
    sw.add_argument("--resume", action="store_true", help="continue a sweep that stopped")
    sw.add_argument("--scheduler", help="a Dask scheduler (tcp://HOST:PORT) to run batches on")
    sw.add_argument("--workers", type=int, help="a local Dask cluster of N worker processes")
    sw.set_defaults(func=cmd_sweep)
    rp = sub.add_parser("replay", help="our ACC behind a recorded leader, beside the recorded car")
    rp.add_argument("trace", help="trace file (pair, raw OpenACC, csv), folder, or bundled "
                    "name (openacc, platoon7, platoon7_f2_Tesla_Model3, ...)")  # fmt: skip
    _recorded_arguments(rp)
    rp.set_defaults(func=cmd_replay)
    pl = sub.add_parser(
        "platoon", help="a platoon of ours behind a recorded head; string stability"
    )
    pl.add_argument("trace", help="a platoon's folder of pair files, raw OpenACC file, pair "
                    "or csv trace, or bundled name (platoon7)")  # fmt: skip
    pl.add_argument("--cars", type=int, default=4, help="cars in our platoon (default 4)")
    pl.add_argument("--no-frequency", action="store_true", help="skip the frequency test")
    _recorded_arguments(pl)
    pl.set_defaults(func=cmd_platoon)
    _fmu_arguments(sub)
    f = sub.add_parser("fuzzy", help="work with fuzzy engines (.yaml, .fll, .fis, built-in)")
    fs = f.add_subparsers(dest="fuzzy_command", required=True)
    for name, func, helptext in (
        ("surface", cmd_surface, "print an engine's surface and optionally plot it"),
        ("eval", cmd_eval, "evaluate an engine at one point"),
    ):
        c = fs.add_parser(name, help=helptext)
        c.add_argument("engine", help="engine file or built-in name (fc-paper, cc-liu)")
        c.add_argument(
            "--resolution", help="'exact' (default), 'file' or cells of the midpoint rule"
        )
        c.set_defaults(func=func)
    sp = fs.choices["surface"]
    sp.add_argument("--grid", type=int, default=7, help="printed grid points per axis")
    sp.add_argument("--points", type=int, default=61, help="plotted grid points per axis")
    sp.add_argument("--out", help="folder to write the plot to")
    fs.choices["eval"].add_argument("--input", action="append", default=[], metavar="NAME=VALUE")
    cv = fs.add_parser("convert", help="convert an engine file (.fis/.fll/.yaml -> .fll/.yaml)")
    cv.add_argument("source")
    cv.add_argument("target")
    cv.add_argument("--resolution")
    cv.set_defaults(func=cmd_convert)
    return p


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        args.func(args)
    except BrokenPipeError:  # output piped into a reader that stopped early
        return 0
    except (UserError, FuzzyaccError, OSError) as err:
        print(f"fuzzyacc: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
