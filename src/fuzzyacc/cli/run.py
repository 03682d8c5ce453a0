"""``fuzzyacc run``: scenarios in closed loop; metrics, figures and the paper's tables."""

from __future__ import annotations

from ..atomic import write_text
from .common import (
    check_output,
    controller_arguments,
    json_lines,
    markdown,
    save_figure,
    text_table,
    trace_argument,
    write_trace,
)

SHOWN = ("scenario", "peak_speed_kmh", "min_speed_kmh", "final_speed_kmh", "time_to_target_s",
         "max_accel", "min_accel", "min_gap_m", "min_time_gap_s", "collision")  # fmt: skip


def cmd_run(args) -> None:
    import pandas as pd

    from ..control.saturation import load_profiles
    from ..control.settings import load_settings
    from ..metrics.reference import figures, reference_table
    from ..metrics.suite import score
    from ..report.run import run_figure
    from ..scenario.library import resolve
    from ..sim.closed_loop import simulate

    json_out = check_output("--json", args.json)
    out = check_output("--out", args.out, folder=True)
    trace = check_output("--trace", args.trace_out, folder=True)
    cases = resolve(args.scenario)  # every file is checked before anything is written
    settings = load_settings(args.settings)
    profiles = load_profiles(settings)
    runs = simulate([s for s, _ in cases], profile=args.profile, controller=args.controller,
                    settings=settings)  # fmt: skip
    rows, computed = [], {}
    for scenario, _ in cases:
        got = figures(runs[runs["scenario"] == scenario.name], scenario.set_speed)
        computed[scenario.name] = got
        rows.append({"scenario": scenario.name, "controller": args.controller,
                     "profile": scenario.profile or args.profile, **got})  # fmt: skip
    metrics = pd.DataFrame(rows)
    print(f"controller {args.controller}, saturation profile {args.profile}")
    print(text_table(metrics[list(SHOWN)]))
    table = reference_table(runs, cases, computed)
    if len(table):
        print(f"\npublished figures beside ours ({table.within.sum()} of {len(table)} within "
              "1.5 km/h for speeds, 15 % otherwise):")  # fmt: skip
        print(text_table(table))
    if json_out:
        write_text(json_out, json_lines(rows))
        print(f"\nwrote {json_out}")
    if out:
        for scenario, ref in cases:
            stem = f"fig{ref.figure}-{scenario.name}" if ref and ref.figure else scenario.name
            title = scenario.name + (
                f" (the paper's Figure {ref.figure})" if ref and ref.figure else ""
            )
            frame = runs[runs["scenario"] == scenario.name]
            ran = scenario.profile or args.profile
            row = score(frame, scenario, profiles, args.profile)  # its collision, takeovers
            fig = run_figure(frame, scenario, f"{title}: {args.controller}, {ran}", profiles[ran],
                             row=row)  # fmt: skip
            save_figure(fig, out / f"{stem}.png")
        write_text(out / "metrics.csv", metrics.to_csv(index=False))
        if len(table):
            write_text(out / "reference.csv", table.to_csv(index=False))
            write_text(out / "reference.md", markdown(table))
        print(f"wrote figures and tables to {out}/")
    if trace:
        write_trace(trace, runs, args.controller)


def add(sub) -> None:
    r = sub.add_parser("run", help="run scenarios in closed loop; metrics, figures, tables")
    r.add_argument("scenario", help="built-in scenario, group (paper) or scenario file "
                   "(fuzzyacc list scenarios)")  # fmt: skip
    r.add_argument("--json", help="write the metrics as JSON Lines, one object per scenario")
    r.add_argument("--out", help="folder for figures and tables")
    controller_arguments(r)
    trace_argument(r)
    r.set_defaults(func=cmd_run)
