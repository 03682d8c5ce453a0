"""The plan's arrays packed into three buffers: the kernel sees every one of them as it
was built, in its order."""

import inspect

import numpy as np
import pytest

from fuzzyacc.fuzzy import _kernels as K
from fuzzyacc.fuzzy._plan import FIELDS, build_plan, pack
from fuzzyacc.fuzzy.io import builtin_engine


def _unpacked_names(func, call):
    source = inspect.getsource(func).split(f") = {call}(")[0]
    names = source[source.rindex("(") + 1 :].replace("\n", " ").split(",")
    return [n.strip().lstrip("_") for n in names if n.strip()]


def test_fields_follow_the_kernel():
    assert _unpacked_names(K._general_rows, "unpack") == [f for f, _ in FIELDS]


def test_the_grid_paths_fields_are_the_ones_it_names():
    plan = build_plan(builtin_engine("cc-liu"))
    names = _unpacked_names(K._fast_eval, "unpack_grid")
    views = K.unpack_grid.py_func(*plan.packed)
    assert len(names) == len(views)
    for name, view in zip(names, views, strict=True):
        np.testing.assert_array_equal(view, plan.args[name], err_msg=name)


@pytest.mark.parametrize("name", ["fc-paper", "cc-liu"])
def test_pack_round_trip(name):
    plan = build_plan(builtin_engine(name))
    fb, ib, bb, meta = pack(plan.args)
    t = K.unpack.py_func(fb, ib, bb, meta)  # the same slicing as compiled
    assert len(t) == len(FIELDS)
    for (field, kind), view in zip(FIELDS, t, strict=True):
        want = np.asarray(plan.args[field])
        assert view.shape == want.shape, field
        assert view.dtype.kind == np.dtype(want.dtype).kind or kind[0] == "b", field
        np.testing.assert_array_equal(view, want, err_msg=field)


def test_a_field_of_the_wrong_rank_is_refused():
    plan = build_plan(builtin_engine("fc-paper"))
    args = dict(plan.args, bp=plan.args["bp"].ravel())
    with pytest.raises(ValueError, match="plan field bp: 1 dimensions, f2 expected"):
        pack(args)
