"""Agreement with fuzzylite: every supported example engine against its expected table.

pyfuzzylite (run in the peer environment) ships 61 engines (.fll) with tables (.fld).
Each one we support is read by our FLL reader and evaluated on the table's inputs.
"""

import numpy as np
import pytest

from fuzzyacc.fuzzy import FormatError, fll

#: Examples we do not run, with the reason (docs/fuzzy.md lists them).
SKIPPED = {
    "mamdani/laundry.fll": "chained engines",
    "mamdani/simple_dimmer_chained.fll": "chained engines",
    "mamdani/simple_dimmer_inverse.fll": "chained engines",
    "takagi_sugeno/approximation.fll": "Function terms are not supported",
    "terms/function.fll": "Function terms are not supported",
    "takagi_sugeno/matlab/juggler.fll": "duplicate term 'out1mf'",
    "tsukamoto/tsukamoto.fll": "Tsukamoto outputs are not supported",
}
#: The one example whose table pyfuzzylite itself does not reproduce (checked below).
TABLE_DIFFERS = {"terms/discrete.fll"}
#: fuzzylite carries a consequent's hedges on to the rule's later consequents.
CUMULATIVE_HEDGES = {"takagi_sugeno/octave/sugeno_tip_calculator.fll"}


def load_table(path):
    names = path.read_text().splitlines()[0].split()
    return names, np.loadtxt(path, skiprows=1, ndmin=2)


def relative_error(engine, got, want):
    span = np.array([o.range[1] - o.range[0] for o in engine.outputs])
    diff = np.where(np.isnan(got) & np.isnan(want), 0.0, np.abs(got - want)) / span
    return np.where(np.isnan(diff), np.inf, diff)


@pytest.fixture(scope="module")
def examples(fuzzylite_examples):
    found = sorted(
        p.relative_to(fuzzylite_examples).as_posix() for p in fuzzylite_examples.rglob("*.fll")
    )
    assert len(found) == 61
    return fuzzylite_examples, found


def test_skipped_examples_fail_for_the_stated_reason(examples):
    root, found = examples
    for rel in SKIPPED:
        assert rel in found
        with pytest.raises(FormatError, match=SKIPPED[rel]):
            fll.read(root / rel)


def supported(examples):
    root, found = examples
    return [(root, rel) for rel in found if rel not in SKIPPED]


def test_tables_match_at_fuzzylite_resolution(examples, peers):
    checked = 0
    for root, rel in supported(examples):
        engine = fll.read(root / rel, resolution="file")
        _, table = load_table((root / rel).with_suffix(".fld"))
        n = len(engine.inputs)
        got = engine(table[:, :n])
        err = relative_error(engine, got, table[:, n:])
        if rel in TABLE_DIFFERS:
            live = np.array(
                peers(
                    "fuzzylite_eval.py",
                    "eval",
                    str(root / rel),
                    "1000",
                    stdin=table[:, :n].tolist(),
                ),
                dtype=float,
            )
            assert relative_error(engine, got, live).max() <= 1e-6, rel
            assert relative_error(engine, live, table[:, n:]).max() > 1e-5  # theirs, not ours
        elif rel in CUMULATIVE_HEDGES:
            # the first consequent's output carries no earlier hedge: it must agree
            assert err[:, 0].max() <= 1e-6, rel
            assert err[:, 1:].max() > 1e-3  # the documented difference shows
        else:
            assert err.max() <= 1e-6, f"{rel}: {err.max():.2e}"
        checked += 1
    assert checked == 61 - len(SKIPPED)


SHRINK = [
    "mamdani/simple_dimmer.fll",
    "mamdani/obstacle_avoidance.fll",
    "mamdani/matlab/tipper.fll",
    "mamdani/matlab/shower.fll",
    "terms/triangle.fll",
    "terms/trapezoid.fll",
    "terms/ramp.fll",
]


@pytest.mark.parametrize("rel", SHRINK)
def test_exact_mode_differs_only_by_fuzzylite_discretisation(examples, peers, rel):
    root, _ = examples
    engine = fll.read(root / rel)  # exact
    assert all(engine.is_exact(o) for o in engine.output_names)
    _, table = load_table((root / rel).with_suffix(".fld"))
    x = table[::5, : len(engine.inputs)]
    exact = engine(x)
    errors = []
    for resolution in (100, 1000, 10000):
        theirs = np.array(
            peers("fuzzylite_eval.py", "eval", str(root / rel), str(resolution), stdin=x.tolist()),
            dtype=float,
        )
        errors.append(relative_error(engine, exact, theirs).max())
    assert errors[0] > 1e-6  # fuzzylite's 100 cells leave a visible discretisation
    assert errors[1] <= 5e-4  # at pyfuzzylite's default of 1000 cells
    assert errors[0] > errors[1] > errors[2]  # and it shrinks as fuzzylite refines
    assert errors[2] <= 1e-5


def test_exact_mode_against_all_tables(examples):
    """Exact (or 10^4-cell) results stay within fuzzylite's 1000-cell discretisation."""
    for root, rel in supported(examples):
        if rel in TABLE_DIFFERS | CUMULATIVE_HEDGES:
            continue
        engine = fll.read(root / rel)
        _, table = load_table((root / rel).with_suffix(".fld"))
        n = len(engine.inputs)
        assert relative_error(engine, engine(table[:, :n]), table[:, n:]).max() <= 2e-4, rel
