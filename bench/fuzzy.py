"""Benchmark: the paper's FC engine (2 inputs, 49 rules, 3 outputs, centroid) in fuzzyacc
and in the peers (pyfuzzylite, scikit-fuzzy, simpful), measured side by side in one run.

Run as ``.venv/bin/python bench/fuzzy.py`` after ``make test`` (which builds the peer
environment .venv-peers; this script builds it itself if it is missing). Prints each
figure with the numpy it ran on, the ratios to the fastest peer, and last one JSON line.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np

from _fuzzy_peers import best  # the same timing rule for us and the peers
from fuzzyacc.fuzzy.io import builtin_engine

ROOT = Path(__file__).resolve().parent.parent
PEERS_PY = ROOT / ".venv-peers" / "bin" / "python"
BATCH = 100_000
SINGLE_CALLS = 20_000


def ensure_peers() -> None:
    if not PEERS_PY.is_file():
        subprocess.run(["make", "-C", str(ROOT), "peers"], check=True)


def ours(engine, x: np.ndarray) -> dict:
    engine(x[:10])  # compile / load the kernels
    batch_s = best(lambda: engine(x), 7)
    one = x[:1].copy()

    def singles():
        for _ in range(SINGLE_CALLS):
            engine(one)

    single_s = best(singles, 3)
    return {"batch_evals_per_s": BATCH / batch_s, "single_call_us": single_s / SINGLE_CALLS * 1e6}


def main() -> None:
    ensure_peers()
    engine = builtin_engine("fc-paper")
    rules = [
        [r.propositions()[0].term, r.propositions()[1].term, *(c.term for c in r.consequents)]
        for r in engine.rules
    ]
    x = np.random.default_rng(0).uniform(-3, 3, (BATCH, 2))
    job = json.dumps({"rules": rules, "inputs": x[:2000].tolist()})
    proc = subprocess.run(
        [str(PEERS_PY), str(ROOT / "bench" / "_fuzzy_peers.py")],
        input=job,
        capture_output=True,
        text=True,
        check=True,
    )
    theirs = json.loads(proc.stdout)
    mine = ours(engine, x)  # after the peers, so both see the machine in the same state
    peers = theirs["peers"]
    fast_batch = max(peers, key=lambda p: peers[p]["batch_evals_per_s"])
    fast_single = min(peers, key=lambda p: peers[p]["single_call_us"])
    print(f"{'engine':<14}{'numpy':<9}{'batch evals/s':>16}{'single call µs':>18}")
    print(
        f"{'fuzzyacc':<14}{np.__version__:<9}{mine['batch_evals_per_s']:>16.4g}"
        f"{mine['single_call_us']:>18.4g}   (batch of {BATCH})"
    )
    for name, fig in peers.items():
        print(
            f"{name:<14}{theirs['numpy']:<9}{fig['batch_evals_per_s']:>16.4g}"
            f"{fig['single_call_us']:>18.4g}   (batch of {fig['batch_size']}, "
            f"{fig['single_calls']} single calls{'; ' + fig['note'] if 'note' in fig else ''})"
        )
    ratio_batch = mine["batch_evals_per_s"] / peers[fast_batch]["batch_evals_per_s"]
    ratio_single = peers[fast_single]["single_call_us"] / mine["single_call_us"]
    print(f"batch: {ratio_batch:.0f}x {fast_batch}; single call: {ratio_single:.0f}x {fast_single}")
    result = {
        "batch_evals_per_s": mine["batch_evals_per_s"],
        "single_call_us": mine["single_call_us"],
        "fastest_peer": fast_batch,
        "fastest_peer_single": fast_single,
        "ratio_batch_vs_fastest_peer": ratio_batch,
        "ratio_single_vs_fastest_peer": ratio_single,
        "numpy_ours": np.__version__,
        "numpy_peers": theirs["numpy"],
        "peers": peers,
    }
    print(json.dumps(result))


if __name__ == "__main__":
    sys.exit(main())
