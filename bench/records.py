"""Behaviour unchanged: the records of a fixed set of runs, saved and compared to the bit.

Before a change that must not change behaviour, ``--save DIR`` writes every numeric
channel of these runs; after it, ``--check DIR`` runs them again and compares each
channel byte for byte:

- the paper's four tests with the fuzzy PID and the fixed PID, both saturation
  profiles (compiled loop);
- the standard suite, and the ``targets`` and ``ncap-ccr`` suites (roads with lanes and
  bends, the radar's tracker) (``run_suite``, compiled loop);
- 300 random scenarios of ``examples/sweep-lead-brake.yaml`` (one batch, the sweep's
  own draws, radar noise included);
- the peers (``sumo-acc``, ``idm``, ``mpc``) and the fuzzy PID in the loop stepped
  from Python on the paper's four tests;
- a platoon of four behind the first OpenACC trace, and the OpenACC replay.

Run as ``.venv/bin/python bench/records.py --save DIR`` (or ``--check DIR``); the last
line is one JSON object: ``identical`` (bool), ``runs``, ``channels`` and, on a check,
``differing`` (the saved run/channel pairs that differ or are gone) and ``added``
(channels the saved records do not hold: new ones, not compared).
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

HERE = Path(__file__).parent
PAPER = ("paper-fc-follow", "paper-fc-cutin", "paper-cc-accel", "paper-cc-decel")


def _numeric(frame) -> dict[str, np.ndarray]:
    return {c: frame[c].to_numpy(dtype=float) for c in frame.columns
            if c != "scenario" and frame[c].dtype.kind in "biuf"}  # fmt: skip


def runs():
    """Yield ``(name, DataFrame)`` for every run of the module doc."""
    import pandas as pd

    from fuzzyacc.metrics.replay import platoon, replay
    from fuzzyacc.metrics.suite import run_suite
    from fuzzyacc.scenario.library import resolve
    from fuzzyacc.scenario.recorded import resolve_traces
    from fuzzyacc.scenario.sweep import load_sweep
    from fuzzyacc.sim.closed_loop import simulate

    paper = [s for name in PAPER for s, _ in resolve(name)]
    for profile in ("paper", "iso15622"):
        for key, controller in (("fuzzy", "fuzzy-pid"), ("pid", "pid")):
            yield f"paper/{profile}/{key}", simulate(paper, profile=profile, controller=controller)
    for suite in ("standard", "targets", "ncap-ccr"):
        yield f"suite/{suite}", run_suite([s for s, _ in resolve(suite)])[0]
    with tempfile.TemporaryDirectory() as tmp:  # the example sweep, 300 samples
        text = (HERE.parent / "examples" / "sweep-lead-brake.yaml").read_text()
        (Path(tmp) / "sweep.yaml").write_text(text.replace("samples: 200", "samples: 300"))
        sweep = load_sweep(Path(tmp) / "sweep.yaml")
    sampled = [sweep.scenario(i) for i in range(len(sweep.table))]
    yield f"random/{len(sampled)}", simulate(sampled, profile="iso15622")
    for c in ("sumo-acc", "idm", "mpc", "fuzzy-pid"):
        frame = simulate(paper, profile="iso15622", controller=c, timed=True)
        yield f"stepped/{c}", frame[[k for k in frame.columns if k not in ("mpc_solve_us",)]]
    traces = resolve_traces("openacc")
    yield "platoon/openacc", platoon(traces[0], cars=4)["frame"]
    yield "replay/openacc", pd.concat([r.frame for r in replay(traces)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--save", type=Path, help="write the records here")
    mode.add_argument("--check", type=Path, help="compare against the records saved here")
    args = ap.parse_args()
    records = {f"{name}:{c}": x for name, frame in runs() for c, x in _numeric(frame).items()}
    n_runs = len({k.split(":")[0] for k in records})
    if args.save:
        args.save.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(args.save / "records.npz", **records)
        print(json.dumps({"identical": True, "runs": n_runs, "channels": len(records)}))
        return
    saved = np.load(args.check / "records.npz")
    # a channel the saved records lack is new (reported, not a difference); one they
    # hold that the runs lack is lost (a difference)
    added = sorted(set(records) - set(saved.files))
    differing = sorted(
        k for k in saved.files
        if k not in records
        or saved[k].shape != records[k].shape or saved[k].tobytes() != records[k].tobytes()
    )  # fmt: skip
    for k in differing[:20]:
        print("differs:", k, file=sys.stderr)
    print(json.dumps({"identical": not differing, "runs": n_runs, "channels": len(saved.files),
                      "differing": differing, "added": added}))  # fmt: skip
    sys.exit(1 if differing else 0)


if __name__ == "__main__":
    main()
