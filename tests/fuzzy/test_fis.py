"""MATLAB .fis import: the documented format, and clear errors."""

import numpy as np
import pytest

from fuzzyacc.fuzzy import FormatError, fis
from fuzzyacc.fuzzy.rules import Proposition

DATA = __import__("pathlib").Path(__file__).parent / "data"


def test_tipper_reads_and_is_symmetric():
    e = fis.read(DATA / "tipper.fis")
    assert e.input_names == ["service", "food"] and e.output_names == ["tip"]
    assert [r.text() for r in e.rules][1] == "if service is good then tip is average"
    assert e.blocks[0].disjunction == "Maximum"
    # service 5, food 5: only 'good' fires fully, cheap and generous equally: 15 exactly
    assert e(np.array([[5.0, 5.0]]))[0, 0] == pytest.approx(15.0, abs=1e-12)
    assert e(np.array([[0.0, 0.0]]))[0, 0] < 10 < e(np.array([[10.0, 10.0]]))[0, 0]


def test_inputs_are_clipped_to_range_as_matlab_does():
    e = fis.read(DATA / "tipper.fis")
    np.testing.assert_array_equal(e(np.array([[-3.0, 14.0]])), e(np.array([[0.0, 10.0]])))


def test_sugeno_weighted_average_by_hand():
    e = fis.read(DATA / "sugeno.fis")
    assert e.rules[1].propositions()[0] == Proposition("a", "high", ("not",))
    a, b = 0.6, 0.25
    w1 = a * 2 * b**2  # trimf high at a, times smf at b (prod)
    w2 = 0.5 * (1 - a)
    z1 = 2 * a - b + 0.5
    want = (w1 * z1 + w2 * 3) / (w1 + w2)
    assert e(np.array([[a, b]]))[0, 0] == pytest.approx(want, rel=1e-13)


@pytest.mark.parametrize(
    ("replace", "message"),
    [
        (("Type='mamdani'", "Type='tsukamoto'"), "unsupported Type"),
        (("'gaussmf',[1.5 0]", "'foomf',[1.5 0]"), "unsupported membership function type 'foomf'"),
        (("'gaussmf',[1.5 0]", "'gaussmf',[1.5]"), "gaussmf takes 2 parameters"),
        (("1 1, 1 (1) : 2", "1 1 1, 1 (1) : 2"), "rule needs 2 input and 1 output indices"),
        (("1 1, 1 (1) : 2", "1 1, 1 (1) : 3"), "connective must be 1"),
        (("1 1, 1 (1) : 2", "4 1, 1 (1) : 2"), "rule names MF of 'service' 4 of 3"),
        (("Range=[0 10]", "Range=[0]"), "Range needs two numbers"),
        (("NumMFs=2", "NumMFs=5"), "NumMFs=5 but 2 MF lines"),
        (("AndMethod='min'", "AndMethod='mystery'"), "unsupported method"),
    ],
)
def test_errors_name_the_line(replace, message):
    text = (DATA / "tipper.fis").read_text().replace(*replace, 1)
    with pytest.raises(FormatError, match=message) as err:
        fis.loads(text, "x.fis")
    assert str(err.value).startswith("x.fis")
    assert "\n" not in str(err.value)
