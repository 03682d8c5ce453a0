"""The optimiser, through its ask/tell interface: CMA-ES (``cma``) on the unit cube.

Its random numbers come from a generator of its own seeded by the tune's seed, never
from numpy's global one, so the same seed asks the same candidates whatever else the
process draws, and a tune resumed from its checkpoint asks again exactly what it had
asked (:meth:`CMA.replay`).
"""

from __future__ import annotations

import numpy as np

from ..errors import require


class CMA:
    """CMA-ES from ``x0`` (in [0, 1]^n) with step ``sigma`` (of the cube's side),
    ``population`` candidates a generation."""

    def __init__(self, x0, sigma: float, population: int, seed: int):
        cma = require("cma", "tune", "fuzzyacc tune")
        rng = np.random.default_rng(seed)

        def randn(*shape):
            return rng.standard_normal(shape)

        opts = {"popsize": population, "bounds": [0.0, 1.0], "randn": randn, "seed": np.nan,
                "verbose": -9, "verb_log": 0, "verb_disp": 0, "tolfun": 0.0,
                "tolfunhist": 0.0, "tolx": 1e-9, "maxiter": np.inf}  # fmt: skip
        if np.size(x0) == 1:  # cma's limit on the steps by the bounds fails in one dimension
            opts["maxstd"] = np.inf
        self.es = cma.CMAEvolutionStrategy(np.asarray(x0, dtype=float), sigma, opts)

    def tell(self, objective) -> None:
        """The objectives (lower is better) of what :meth:`ask` gave last."""
        self.es.tell(self._asked, [float(f) for f in objective])

    def ask(self) -> np.ndarray:
        """The next generation's candidates (population, n), within the cube."""
        self._asked = self.es.ask()
        return np.clip(np.array(self._asked, dtype=float), 0.0, 1.0)

    def replay(self, candidates, objective) -> bool:
        """Ask again and tell a recorded generation; False if what it asks is not what
        was recorded (another tune, another version of the optimiser)."""
        asked = self.ask()
        if asked.shape != np.shape(candidates) or not np.array_equal(asked, candidates):
            return False
        self.tell(objective)
        return True

    def stopped(self) -> str | None:
        """Why the optimiser has converged, or None."""
        why = self.es.stop()
        return ", ".join(sorted(why)) if why else None
