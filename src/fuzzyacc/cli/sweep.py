"""``fuzzyacc sweep``: a sweep file's samples on the batch axis, results in Parquet, in
this process or on a Dask cluster."""

from __future__ import annotations

import logging
from pathlib import Path

from ..errors import require
from .common import UserError, check_output, showing_progress


def _client(args):
    """A Dask client for --scheduler ADDRESS or --workers N, or None (this process)."""
    if args.scheduler and args.workers:
        raise UserError("--scheduler and --workers: give one or the other")
    if args.workers is not None and args.workers < 1:
        raise UserError(f"--workers: must be >= 1, got {args.workers}")
    if not (args.scheduler or args.workers):
        return None
    require("distributed", "scale", "a sweep on a Dask cluster")
    from dask.distributed import Client, LocalCluster

    # Dask logs each lost connection with its traceback; what failed is said in one line
    # (runner: the cluster failed; go on with --resume)
    for name in [n for n in logging.root.manager.loggerDict if n.startswith("distributed")]:
        logging.getLogger(name).setLevel(logging.CRITICAL)  # Dask's config sets each own

    if args.scheduler:
        try:
            return Client(args.scheduler, timeout="10s")
        except (OSError, TimeoutError, ValueError) as err:
            raise UserError(f"--scheduler: cannot reach {args.scheduler}: {err}") from None
    # listening on this machine only (docs/sweeps.md: trust)
    cluster = LocalCluster(
        n_workers=args.workers, threads_per_worker=1, dashboard_address=None, host="127.0.0.1"
    )
    return Client(cluster)


def cmd_sweep(args) -> None:
    from ..metrics.sweep import failures
    from ..runner import run_sweep, save_worst
    from ..scenario.sweep import load_sweep

    out = check_output("--out", args.out)
    if out.suffix.lower() != ".parquet":
        raise UserError(f"--out: a .parquet file, got {args.out!r}")
    sweep = load_sweep(args.file)  # every sample's ends are checked first
    worst_dir = out.with_name(out.stem + ".worst")
    if worst_dir.is_symlink():  # checked before the run: nothing written through it
        raise UserError(f"--out: {worst_dir} is a symlink; the worst samples are not "
                        "written through one")  # fmt: skip
    client = _client(args)
    try:
        with showing_progress(f"sweep {Path(args.file).name}", unit="samples") as update:
            table = run_sweep(sweep, out, resume=args.resume, client=client, progress=update)
    finally:
        if client is not None:
            client.close()
    summary = failures(table)
    worst = save_worst(sweep, table, worst_dir)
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


def add(sub) -> None:
    sw = sub.add_parser("sweep", help="run a sweep file: samples on the batch axis, Parquet")
    sw.add_argument("file", help="sweep file (YAML): base scenario, parameters, samples")
    sw.add_argument("--out", required=True, help="results file (.parquet), one row per sample")
    sw.add_argument("--resume", action="store_true", help="continue a sweep that stopped")
    sw.add_argument("--scheduler", help="a Dask scheduler (tcp://HOST:PORT) to run batches on")
    sw.add_argument("--workers", type=int, help="a local Dask cluster of N worker processes")
    sw.set_defaults(func=cmd_sweep)
