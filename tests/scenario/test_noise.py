"""The radar's counter-based noise: a function of (seed, step, channel) only, and
normal in distribution (the polar method's pairs)."""

import numba as nb
import numpy as np
from scipy import stats

from fuzzyacc.scenario import _kernels as K


@nb.njit
def _pairs(seed, n, channel):
    out = np.empty((n, 2))
    for i in range(n):
        out[i, 0], out[i, 1] = K.normal_pair(seed, i, channel)
    return out


def test_normal_pairs_are_independent_standard_normals():
    z = _pairs(11, 200_000, 5)
    n = z.shape[0]
    for column in z.T:
        assert abs(column.mean()) < 5 / np.sqrt(n)
        assert abs(column.var() - 1.0) < 5 * np.sqrt(2 / n)
        assert abs(stats.kurtosis(column)) < 5 * np.sqrt(24 / n)  # normal tails
        assert stats.kstest(column, "norm").pvalue > 1e-4
    assert abs(np.corrcoef(z.T)[0, 1]) < 5 / np.sqrt(n)
    # the product of the pair: zero mean, no dependence of one's size on the other's
    assert abs(np.corrcoef(z[:, 0] ** 2, z[:, 1] ** 2)[0, 1]) < 5 / np.sqrt(n)


def test_noise_depends_on_seed_step_and_channel_only():
    a = _pairs(3, 1000, 4)
    assert np.array_equal(a, _pairs(3, 1000, 4))
    assert not np.array_equal(a, _pairs(4, 1000, 4))
    assert not np.array_equal(a, _pairs(3, 1000, 5))
