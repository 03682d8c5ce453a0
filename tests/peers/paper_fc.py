"""Peer-environment helper: the paper's FC rule base built by hand in the peers.

stdin (JSON): {"rules": [[E2 term, Vr term, Kp, Ki, Kd], ...], "inputs": [[e2, vr], ...],
"skfuzzy_points": N}. stdout: {"pyfuzzylite": [[Kp, Ki, Kd], ...], "skfuzzy": [...]}.
The builders are the benchmark's (bench/_fuzzy_peers.py): one construction for both.
"""

import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
from _fuzzy_peers import pyfuzzylite, skfuzzy

job = json.load(sys.stdin)
x = np.asarray(job["inputs"], dtype=float)
one = skfuzzy(job["rules"], job["skfuzzy_points"])
print(
    json.dumps(
        {
            "pyfuzzylite": pyfuzzylite(job["rules"])(x).tolist(),
            "skfuzzy": [one(a, b) for a, b in x],
        }
    )
)
