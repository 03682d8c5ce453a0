"""Records thinned for display: per bucket of samples its first, least, greatest and
last, so every peak a person would see at a figure's width stays where it was.

The logs (``--trace``) keep the full resolution; only figures are thinned.
"""

from __future__ import annotations

import numpy as np

#: buckets across a report's figure: about two pixels each on a wide screen
BUCKETS = 500


def keep(channels: list[np.ndarray], buckets: int = BUCKETS) -> np.ndarray:
    """Sorted sample indices to draw all ``channels`` (equal-length arrays) in
    ``buckets`` columns: every sample where there are at most four a bucket, else per
    bucket its first and last and each channel's least and greatest (NaN ignored)."""
    n = len(channels[0]) if channels else 0
    if n <= 4 * buckets:
        return np.arange(n)
    edges = np.linspace(0, n, buckets + 1).astype(np.int64)
    starts = edges[:-1]
    picked = [starts, edges[1:] - 1]
    for y in channels:
        y = np.asarray(y, dtype=float)
        low = np.where(np.isnan(y), np.inf, y)
        high = np.where(np.isnan(y), -np.inf, y)
        picked.append(starts + _reduce_arg(low, edges, np.minimum))
        picked.append(starts + _reduce_arg(high, edges, np.maximum))
    return np.unique(np.concatenate(picked))


def _reduce_arg(y: np.ndarray, edges: np.ndarray, ufunc) -> np.ndarray:
    """Per bucket ``[edges[k], edges[k+1])`` the offset of its extreme under ``ufunc``."""
    best = ufunc.reduceat(y, edges[:-1])
    sizes = np.diff(edges)
    bucket = np.repeat(np.arange(sizes.size), sizes)
    hit = np.flatnonzero(y == best[bucket])  # every bucket has one: its extreme
    _, first = np.unique(bucket[hit], return_index=True)  # ties: the first wins
    return hit[first] - edges[:-1]
