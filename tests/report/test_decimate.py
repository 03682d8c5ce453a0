"""Records thinned for display keep what a person sees: every bucket's extremes, the
first and last sample, NaN gaps; short records are left whole."""

from __future__ import annotations

import itertools

import numpy as np

from fuzzyacc.report.decimate import keep


def test_a_short_record_is_left_whole():
    y = np.arange(1000.0)
    assert np.array_equal(keep([y], buckets=250), np.arange(1000))


def test_every_bucket_keeps_its_extremes_first_and_last():
    rng = np.random.default_rng(3)
    n, buckets = 90_001, 500
    y = np.cumsum(rng.normal(size=n))
    z = np.sin(np.arange(n) / 50.0)
    y[12_345] = 1e3  # a spike a person must see
    k = keep([y, z], buckets)
    assert k[0] == 0 and k[-1] == n - 1 and np.all(np.diff(k) > 0)
    assert k.size <= buckets * 6  # first, last and two extremes per channel
    assert 12_345 in k
    edges = np.linspace(0, n, buckets + 1).astype(int)
    for lo, hi in itertools.pairwise(edges):
        mine = k[(k >= lo) & (k < hi)]
        for channel in (y, z):
            assert channel[mine].max() == channel[lo:hi].max()
            assert channel[mine].min() == channel[lo:hi].min()


def test_nan_stretches_keep_their_edges():
    n = 20_000
    gap = np.linspace(50.0, 10.0, n)
    gap[5_000:9_000] = np.nan  # no vehicle ahead for a while
    k = keep([gap], 100)
    thinned = gap[k]
    assert np.nanmax(thinned) == np.nanmax(gap) and np.nanmin(thinned) == np.nanmin(gap)
    assert np.isnan(thinned).any()  # the line still breaks where there was no vehicle
