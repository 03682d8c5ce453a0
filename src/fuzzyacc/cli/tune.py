"""``fuzzyacc tune``: a tune file's search, a generation of candidates a batch;
checkpoints, Parquet, the best settings and a report."""

from __future__ import annotations

import os
import sys

from ..atomic import output_lock, write_text
from .common import check_output


def _bar():
    """A progress callback: generation, evaluations per second, best so far, time
    left; nothing in CI or when piped."""
    if not sys.stderr.isatty() or os.environ.get("CI"):
        return None, None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

    bar = Progress("[progress.description]{task.description}", BarColumn(),
                   MofNCompleteColumn(), "{task.fields[rate]}", "best {task.fields[best]}",
                   TimeRemainingColumn(), transient=True)  # fmt: skip
    task = bar.add_task("tune: generation", total=None, rate="", best="-")
    bar.start()

    def update(done, total, best, population):
        rate = bar.tasks[0].speed
        bar.update(task, completed=done, total=total, best=f"{best:.4g}",
                   rate=f"{rate * population:,.1f} candidates/s" if rate else "")  # fmt: skip

    return bar, update


def cmd_tune(args) -> None:
    from ..report.tune import tune_report
    from ..tune import load_tune, save
    from ..tune.study import Tuner

    out = check_output("--out", args.out, folder=True)
    tune = load_tune(args.file)  # every field, path and range is checked first
    tuner = Tuner(tune, out)  # and every scenario
    bar, update = _bar()
    tuner.progress = update
    with output_lock(out):  # a second tune onto the folder would overwrite this one's
        try:
            study = tuner.run(args.resume)
        finally:
            if bar is not None:
                bar.stop()
        paths = save(study, tune, out)
        heading = (f"{args.file}: controller {tune.spec.controller}, {len(tuner.train)} "
                   f"training and {len(tuner.validation)} validation scenarios, "
                   f"{study.evaluations} candidates")  # fmt: skip
        report = out / "report.html"
        write_text(report, tune_report(f"fuzzyacc tune {args.file}", heading, study, tune))
    best = study.best
    print(
        f"{study.evaluations} candidates in {study.seconds:.1f} s ({study.stopped}); "
        f"objective {best['objective']:.6g}, start {best['start_objective']:.6g}"
    )
    for p in tune.paths:
        print(f"  {p}: {tune.start[p]:.6g} -> {best[p]:.6g}")
    print(f"wrote {paths['settings']}, {paths['candidates']}, {paths['scenarios']} and {report}")


def add(sub) -> None:
    t = sub.add_parser("tune", help="tune a controller's settings against scenarios "
                       "(a tune file): the best settings, every candidate, a report")  # fmt: skip
    t.add_argument("file", help="tune file (YAML; docs/tuning.md)")
    t.add_argument("--out", required=True, help="folder for the results")
    t.add_argument("--resume", action="store_true",
                   help="go on from the folder's checkpoint (the same result as a run "
                   "never stopped)")  # fmt: skip
    t.set_defaults(func=cmd_tune)
