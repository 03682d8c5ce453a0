"""``fuzzyacc replay`` and ``fuzzyacc platoon``: our ACC behind recorded leaders."""

from __future__ import annotations

from ..atomic import write_text
from ..control.settings import POLICIES
from ..report.html import cell
from ..units import kmh_to_ms, ms_to_kmh
from .common import (
    UserError,
    check_output,
    controller_arguments,
    json_and_report,
    json_lines,
    trace_argument,
    write_trace,
)

FREQUENCIES_HZ = (0.01, 0.02, 0.04, 0.07, 0.1, 0.2, 0.4)


def _trace_options(args) -> dict:
    keys = ("time", "speed", "position", "speed_unit", "time_unit")
    return {k: getattr(args, k) for k in keys if getattr(args, k) is not None}


def _run_options(args) -> dict:
    from ..control.settings import load_settings

    return {"profile": args.profile, "controller": args.controller,
            "settings": load_settings(args.settings)}  # fmt: skip


def _set_speed(args):
    if args.set_speed is None:
        return None
    if not args.set_speed > 0:
        raise UserError(f"--set-speed: must be > 0 km/h, got {args.set_speed:g}")
    return float(kmh_to_ms(args.set_speed))


def cmd_replay(args) -> None:
    from ..metrics.replay import replay
    from ..scenario.recorded import resolve_traces

    json_out, report = json_and_report(args)
    series = check_output("--trace", args.trace_out, folder=True)
    traces = resolve_traces(args.trace, **_trace_options(args))
    results = replay(traces, _set_speed(args), args.policy, **_run_options(args))
    rows = []
    for r in results:
        ours, rec = r.ours, r.recorded
        recorded = (
            f"; recorded min gap {cell(rec['min_gap_m'])} m, min time gap "
            f"{cell(rec['min_time_gap_s'])} s"
            if rec
            else "; no recorded follower"
        )
        print(f"{r.trace.name}: ours min gap {cell(ours['min_gap_m'])} m, min time gap "
              f"{cell(ours['min_time_gap_s'])} s, collision {cell(ours['collision'])}"
              + recorded)  # fmt: skip
        rows.append({"trace": r.trace.name, "controller": args.controller,
                     "profile": args.profile, "policy": args.policy,
                     "set_speed_kmh": float(ms_to_kmh(r.scenario.set_speed)),
                     "duration_s": r.trace.duration, "ours": ours, "recorded": rec})  # fmt: skip
    if json_out:
        write_text(json_out, json_lines(rows))
        print(f"wrote {json_out}")
    if report:
        from ..report.replay import replay_report

        heading = f"controller {args.controller}, saturation profile {args.profile}"
        write_text(report, replay_report(results, heading))
        print(f"wrote {report}")
    if series:
        import pandas as pd

        write_trace(series, pd.concat([r.frame for r in results], ignore_index=True),
                    args.controller)  # fmt: skip


def cmd_platoon(args) -> None:
    from ..metrics.replay import platoon
    from ..report.replay import verdict
    from ..scenario.recorded import resolve_platoon

    json_out, report = json_and_report(args)
    series = check_output("--trace", args.trace_out, folder=True)
    if not 1 <= args.cars <= 50:
        raise UserError(f"--cars: must be 1 to 50, got {args.cars}")
    trace = resolve_platoon(args.trace, **_trace_options(args))
    options = _run_options(args)
    result = platoon(trace, args.cars, _set_speed(args), args.policy, **options)
    print(verdict(result))
    for who in ("ours", "recorded"):
        if result[who] is not None:
            print(f"{who}: L2 ratios {_ratios(result[who]['l2_ratio'])}, peak ratios "
                  f"{_ratios(result[who]['peak_ratio'])}")  # fmt: skip
    response = None
    if not args.no_frequency:
        from ..metrics.string import frequency_response

        compared = tuple(dict.fromkeys(("fuzzy-pid", "pid", options.pop("controller"))))
        response = frequency_response(FREQUENCIES_HZ, args.cars, compared, args.policy, **options)
    if json_out:
        write_text(json_out, json_lines([_platoon_json(args, trace, result, response)]))
        print(f"wrote {json_out}")
    if report:
        from ..report.replay import platoon_report

        heading = (f"{args.cars} of our cars ({args.controller}, profile {args.profile}, policy "
                   f"{args.policy}) behind the recorded head of {trace.name}")  # fmt: skip
        write_text(report, platoon_report(result, trace, heading, response))
        print(f"wrote {report}")
    if series:
        write_trace(series, result["frame"], args.controller)


def _ratios(values) -> str:
    return ", ".join(f"{v:.2f}" for v in values) or "-"


def _platoon_json(args, trace, result, response) -> dict:
    from ..metrics.string import damps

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


def _arguments(p) -> None:
    p.add_argument("--json", help="write the results as JSON Lines")
    p.add_argument("--report", help="write an HTML report (self-contained)")
    controller_arguments(p)
    trace_argument(p)
    p.add_argument("--policy", default="constant-time-gap", choices=POLICIES,
                   help="safe-distance policy (default: constant-time-gap)")  # fmt: skip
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


def add(sub) -> None:
    rp = sub.add_parser("replay", help="our ACC behind a recorded leader, beside the recorded car")
    rp.add_argument("trace", help="trace file (pair, raw OpenACC, csv), folder, or bundled "
                    "name (fuzzyacc list traces)")  # fmt: skip
    _arguments(rp)
    rp.set_defaults(func=cmd_replay)
    pl = sub.add_parser("platoon", help="a platoon of ours behind a recorded head; string "
                        "stability")  # fmt: skip
    pl.add_argument("trace", help="a platoon's folder of pair files, raw OpenACC file, pair "
                    "or csv trace, or bundled name (platoon7)")  # fmt: skip
    pl.add_argument("--cars", type=int, default=4, help="cars in our platoon (default 4)")
    pl.add_argument("--no-frequency", action="store_true", help="skip the frequency test")
    _arguments(pl)
    pl.set_defaults(func=cmd_platoon)
