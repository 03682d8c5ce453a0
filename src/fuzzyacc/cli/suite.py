"""``fuzzyacc suite`` and ``fuzzyacc compare``: a suite of scenarios, one controller or
several side by side; safety and ISO checks, HTML reports."""

from __future__ import annotations

from ..atomic import write_text
from .common import (
    UserError,
    check_output,
    controller_arguments,
    json_and_report,
    json_lines,
    profile_argument,
    seed,
    settings_argument,
    showing_progress,
    text_table,
    trace_argument,
    write_trace,
)

SHOWN = ("scenario", "beyond_authority", "safety_pass", "iso_pass", "collision_s",
         "takeover_request_s", "min_gap_m", "min_time_gap_s", "min_decel_2s")  # fmt: skip


def cmd_suite(args) -> None:
    import pandas as pd

    from ..control.settings import load_settings
    from ..metrics.suite import run_suite
    from ..scenario.library import resolve

    json_out, report = json_and_report(args)
    trace = check_output("--trace", args.trace_out, folder=True)
    cases = resolve(args.suite, seed=seed(args.seed))  # every file is checked first
    settings = load_settings(args.settings)
    with showing_progress(f"suite {args.suite}") as update:
        runs, rows = run_suite([s for s, _ in cases], args.profile, args.controller, settings,
                               update)  # fmt: skip
    for r in rows:
        r["controller"] = args.controller
    table = pd.DataFrame(rows)
    print(f"controller {args.controller}, default profile {args.profile}")
    print(text_table(table[list(SHOWN)]))
    safe, iso = int(table.safety_pass.sum()), int(table.iso_pass.sum())
    print(f"\n{safe} of {len(rows)} pass the safety check, {iso} of {len(rows)} the ISO checks")
    if json_out:
        write_text(json_out, json_lines(rows))
        print(f"wrote {json_out}")
    if report:
        from ..report.suite import suite_report

        heading = (f"suite {args.suite}: {len(rows)} scenarios, controller {args.controller}, "
                   f"default profile {args.profile}")  # fmt: skip
        with showing_progress("report") as update:
            page = suite_report(f"fuzzyacc suite {args.suite}", heading, cases, runs, rows,
                                settings, update)  # fmt: skip
        write_text(report, page)
        print(f"wrote {report}")
    if trace:
        write_trace(trace, runs, args.controller)


def _controller_list(text: str | None) -> list[str]:
    from ..control.registry import controller_spec, installed, names, unknown

    if text is None:
        return list(installed())
    chosen = [c.strip() for c in text.split(",") if c.strip()]
    for c in chosen:
        if c not in names():
            raise UserError(unknown(c, "--controllers"))
    if not chosen or len(set(chosen)) != len(chosen):
        raise UserError(f"--controllers: a comma-separated list of distinct names, got {text!r}")
    for c in chosen:
        spec = controller_spec(c)
        if not spec.installed:
            raise UserError(f"--controllers: {c} needs the {spec.extra} extra: "
                            f"pip install 'fuzzyacc[{spec.extra}]'")  # fmt: skip
    return chosen


def cmd_compare(args) -> None:
    from ..control.settings import load_settings
    from ..metrics.controllers import compare_controllers, totals
    from ..scenario.library import resolve

    json_out, report = json_and_report(args)
    trace = check_output("--trace", args.trace_out, folder=True)
    controllers = _controller_list(args.controllers)
    settings = load_settings(args.settings)
    cases = resolve(args.suite, seed=seed(args.seed))  # every file is checked first
    scenarios = [s for s, _ in cases]
    with showing_progress(f"compare on {args.suite}") as update:
        runs, table = compare_controllers(scenarios, controllers, args.profile, settings,
                                          update)  # fmt: skip
    summary = totals(table)
    print(f"suite {args.suite}: {len(scenarios)} scenarios, default profile {args.profile}")
    print(text_table(summary))
    if json_out:
        write_text(json_out, json_lines(table.to_dict("records")))
        print(f"wrote {json_out}")
    if report:
        from ..report.compare import compare_report

        heading = (f"suite {args.suite}: {len(scenarios)} scenarios, controllers "
                   f"{', '.join(controllers)}, default profile {args.profile}; the same car, "
                   "lower controller and plant for all")  # fmt: skip
        with showing_progress("report") as update:
            page = compare_report(f"fuzzyacc compare on {args.suite}", heading, scenarios,
                                  runs, table, update)  # fmt: skip
        write_text(report, page)
        print(f"wrote {report}")
    if trace:
        write_trace(trace, runs)


def add(sub) -> None:
    su = sub.add_parser("suite", help="run a suite of scenarios; safety and ISO checks, report")
    su.add_argument("suite", help="suite name (standard, targets, ncap-ccr), group (paper) "
                    "or folder of files")  # fmt: skip
    su.add_argument("--json", help="write the figures as JSON Lines, one object per scenario")
    su.add_argument("--report", help="write an HTML report (self-contained)")
    trace_argument(su)
    controller_arguments(su)
    su.add_argument("--seed", type=int, help="seed for the files' ranges (default: each file's)")
    su.set_defaults(func=cmd_suite)
    cp = sub.add_parser("compare", help="controllers side by side on a suite: tables, report")
    cp.add_argument(
        "--suite",
        default="standard",
        help="suite name (default: standard; targets, ncap-ccr), group (paper) or folder of files",
    )
    cp.add_argument("--controllers", help="comma-separated (default: every registered one "
                    "whose extra is installed; fuzzyacc list controllers)")  # fmt: skip
    cp.add_argument("--json", help="write JSON Lines, one object per scenario and controller")
    cp.add_argument("--report", help="write an HTML report (self-contained)")
    trace_argument(cp)
    profile_argument(cp)
    settings_argument(cp)
    cp.add_argument("--seed", type=int, help="seed for the files' ranges (default: each file's)")
    cp.set_defaults(func=cmd_compare)
