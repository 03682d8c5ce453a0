"""Running a sweep: batches on the batch axis, results on disk as they finish, resume,
and Dask for scale-out.

Layout beside ``OUT`` (a Parquet file): ``OUT.parts/`` holds ``manifest.json`` (the
sweep's fingerprint and batch plan) and one Parquet file per finished batch, each
written to a temporary name and renamed into place, so a crash at any point leaves only
whole batches. ``resume=True`` runs only the batches not there yet. When all are done,
``OUT`` is written the same way (a temporary file renamed), one row per sample in
sample order; results do not depend on which process or worker ran which batch.
"""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

from .atomic import output_lock, write_parquet, write_text
from .errors import FuzzyaccError, require
from .interrupt import between_units
from .metrics.sweep import check_metrics, run_batch


class SweepError(FuzzyaccError):
    """A sweep that cannot start or resume as asked (one line for the user)."""


def fingerprint(sweep) -> str:
    """Changes whenever the sweep's samples or what is computed of them would."""
    text = json.dumps([sweep.spec.model_dump(), sweep.base_data, sweep.vehicle_data],
                      sort_keys=True, default=str)  # fmt: skip
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def plan(n: int, batch: int) -> list[list[int]]:
    return [list(range(lo, min(lo + batch, n))) for lo in range(0, n, batch)]


def _parts_dir(out: Path) -> Path:
    return out.with_name(out.name + ".parts")


def _prepare(sweep, out: Path, resume: bool) -> tuple[Path, list[list[int]], set[int]]:
    parts = _parts_dir(out)
    batches = plan(len(sweep), sweep.spec.batch)
    manifest = {"fingerprint": fingerprint(sweep), "samples": len(sweep),
                "batch": sweep.spec.batch}  # fmt: skip
    done: set[int] = set()
    if resume and parts.is_dir() and (parts / "manifest.json").is_file():
        old = json.loads((parts / "manifest.json").read_text())
        if old != manifest:
            raise SweepError(f"{out}: --resume: the sweep changed since its run began "
                             "(start it again without --resume)")  # fmt: skip
        done = {int(p.stem.split("-")[1]) for p in parts.glob("part-*.parquet")}
    else:
        if parts.exists():
            shutil.rmtree(parts)
        parts.mkdir(parents=True)
        write_text(parts / "manifest.json", json.dumps(manifest))
    return parts, batches, done


def run_sweep(sweep, out, resume: bool = False, client=None, progress=None):
    """Run ``sweep`` (:func:`fuzzyacc.scenario.sweep.load_sweep`) into ``out``; returns
    the results DataFrame. ``client``: a ``dask.distributed.Client`` to send the
    batches to (None: this process). ``progress(done, total)`` after each batch, in
    samples (as :func:`fuzzyacc.metrics.suite.run_suite` calls it)."""

    require("pyarrow", "scale", "a sweep (its results are Parquet)")
    check_metrics(sweep)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with output_lock(out), between_units() as check:
        return _run_sweep(sweep, out, resume, client, progress, check)


def _run_sweep(sweep, out: Path, resume: bool, client, progress, check):
    import pandas as pd

    parts, batches, done = _prepare(sweep, out, resume)
    todo = [k for k in range(len(batches)) if k not in done]
    total = len(sweep)
    finished = sum(len(batches[k]) for k in done)

    def store(k, rows):
        nonlocal finished
        write_parquet(pd.DataFrame(rows), parts / f"part-{k:06d}.parquet")
        finished += len(batches[k])
        if progress is not None:
            progress(finished, total)

    if progress is not None:
        progress(finished, total)
    if client is None:
        for k in todo:
            check()
            store(k, run_batch(sweep, batches[k]))
    else:
        from dask.distributed import as_completed

        sent = client.scatter(sweep, broadcast=True)
        futures = {client.submit(run_batch, sent, batches[k], pure=False): k for k in todo}
        for future in as_completed(futures):
            store(futures[future], _result(future, finished))  # saved before Ctrl-C
            check()
    check()  # every part is saved: a resume only gathers them
    frames = [pd.read_parquet(parts / f"part-{k:06d}.parquet") for k in range(len(batches))]
    table = pd.concat(frames, ignore_index=True).sort_values("sample", ignore_index=True)
    write_parquet(table, out)
    return table


def _result(future, finished: int):
    """A batch's rows from the cluster; where the cluster failed (its scheduler lost,
    no worker left, a worker killed time and again), one line saying so, the batches
    finished kept. What a batch raised itself is raised as it is."""
    from distributed.comm import CommClosedError
    from distributed.scheduler import KilledWorker, NoValidWorkerError
    from distributed.utils import CancelledError

    try:
        return future.result()
    except (CancelledError, CommClosedError, KilledWorker, NoValidWorkerError,
            TimeoutError) as err:  # fmt: skip
        reason = getattr(err, "reason", None) or (str(err).splitlines() or [""])[0].strip()
        raise SweepError(f"the Dask cluster failed ({type(err).__name__}: {reason}); the "
                         f"{finished} samples finished are kept: go on with --resume"
                         ) from None  # fmt: skip


def save_worst(sweep, table, folder) -> list[Path]:
    """The worst samples by the sweep's ``worst`` metric as scenario files a user can
    run again (``fuzzyacc run FILE``), with their vehicle and settings files beside them
    where the sweep varies those. Returns the scenario files."""
    import yaml

    w = sweep.spec.worst
    if w.keep == 0 or w.metric not in table:
        return []
    ranked = table.dropna(subset=[w.metric]).sort_values(
        [w.metric, "sample"], ascending=[not w.largest, True]
    )
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for _, row in ranked.head(w.keep).iterrows():
        i = int(row["sample"])
        scenario, vehicle, settings = sweep.mappings(i)
        stem = f"sample-{i:07d}"
        header = [f"# {sweep.where}, sample {i}: {w.metric} = {row[w.metric]}"]
        header += [f"#   {p} = {v}" for p, v in sweep.values(i).items()]
        if vehicle is not None:
            write_text(folder / f"{stem}.vehicle.yaml", yaml.safe_dump(vehicle, sort_keys=False))
            scenario.setdefault("host", {})["vehicle"] = f"{stem}.vehicle.yaml"
        if settings:
            write_text(folder / f"{stem}.settings.yaml", yaml.safe_dump(settings, sort_keys=False))
            header.append(f"# run with: fuzzyacc run {stem}.yaml --settings {stem}.settings.yaml")
        scenario.pop("name", None)
        scenario["name"] = stem
        text = "\n".join(header) + "\n" + yaml.safe_dump(scenario, sort_keys=False)
        path = folder / f"{stem}.yaml"
        write_text(path, text)
        written.append(path)
    return written
