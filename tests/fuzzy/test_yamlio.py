"""fuzzyacc's YAML engine file and the built-in engines."""

import numpy as np
import pytest

from fuzzyacc.fuzzy import FormatError, yamlio
from fuzzyacc.fuzzy.io import builtin_engine, load_engine, save_engine
from fuzzyacc.fuzzy.terms import Triangle

REF_FC = {  # the paper's Figure 13, row NS, as printed in the reference
    "NB": "PS,NS,ZO",
    "NM": "PS,NS,ZO",
    "NS": "ZO,ZO,PS",
    "ZO": "ZO,PS,PS",
    "PS": "NS,PS,PM",
    "PM": "NM,PM,PM",
    "PB": "NB,PM,PB",
}


def test_fc_paper_table_matches_the_reference():
    e = builtin_engine("fc-paper")
    row = {
        r.propositions()[1].term: ",".join(c.term for c in r.consequents)
        for r in e.rules
        if r.propositions()[0].term == "NS"
    }
    assert row == REF_FC
    # symmetric in E2, as the paper's prose says
    x = np.random.default_rng(0).uniform(-3, 3, (500, 2))
    np.testing.assert_allclose(e(x), e(x * [-1, 1]), atol=1e-12)
    assert e.inputs[0].terms["NB"] == Triangle(-3, -3, -2)


def test_cc_liu_orientation_rows_are_error():
    e = builtin_engine("cc-liu")
    # e = NB (far below set speed... error large negative), ec = NB: dKp PB, dKi NB, dKd PS
    y = e.evaluate({"e": -3.0, "ec": -3.0})
    assert y["dKp"] == pytest.approx(8 / 3) and y["dKi"] == pytest.approx(-8 / 3)
    assert y["dKd"] == pytest.approx(1.0)
    # the varying cell: dKd at (PM, NM) is NS
    assert e.evaluate({"e": 2.0, "ec": -2.0})["dKd"] == pytest.approx(-1.0)


def test_yaml_round_trip(tmp_path):
    e = builtin_engine("cc-liu")
    save_engine(e, tmp_path / "cc.yaml")
    again = load_engine(tmp_path / "cc.yaml")
    x = np.random.default_rng(1).uniform(-3, 3, (300, 2))
    np.testing.assert_array_equal(again(x), e(x))


BASE = """
name: t
inputs:
  a: {range: [0, 1], terms: {lo: [trimf, 0, 0, 1], hi: [Triangle, 0, 1, 1]}}
outputs:
  y: {range: [0, 1], terms: {lo: [trimf, 0, 0, 1], hi: [trimf, 0, 1, 1]}}
rules: ["if a is lo then y is hi"]
"""


def test_minimal_file_works():
    e = yamlio.loads(BASE)
    assert e(np.array([[0.0]]))[0, 0] == pytest.approx(2 / 3)


@pytest.mark.parametrize(
    ("replace", "message"),
    [
        (
            ("range: [0, 1], terms: {lo", "range: [1, 0], terms: {lo"),
            "inputs.a.range: min must be below max",
        ),
        (
            ("[trimf, 0, 0, 1], hi: [Tri", "[trimf, 0, x, 1], hi: [Tri"),
            r"inputs.a.terms.lo\[2\]: must be a number",
        ),
        (
            ("[trimf, 0, 0, 1], hi: [Tri", "[blob, 0, 0, 1], hi: [Tri"),
            "inputs.a.terms.lo: unknown shape 'blob'",
        ),
        (("name: t", "name: t\ncolour: red"), "file: unknown key 'colour'"),
        (("rules: [", "ruels: ["), "unknown key 'ruels'"),
        (("then y is hi", "then y is mid"), "output 'y' has no term 'mid'"),
        (("inputs:", "inputs: 3\nx:"), "unknown key 'x'"),
    ],
)
def test_errors_name_the_field(replace, message):
    with pytest.raises(FormatError, match=message) as err:
        yamlio.loads(BASE.replace(*replace, 1), "e.yaml")
    assert str(err.value).startswith("e.yaml")


@pytest.mark.parametrize("text", ["", "[1, 2", "!!python/object/apply:os.system ['echo hi']"])
def test_empty_broken_or_unsafe_yaml_is_refused(text):
    with pytest.raises(FormatError):
        yamlio.loads(text, "e.yaml")


def test_table_cell_count_is_checked():
    text = (
        open(builtin_engine.__globals__["resources"].files("fuzzyacc") / "data/fuzzy/fc-paper.yaml")
        .read()
        .replace("ZO PM NM]", "ZO PM]", 1)
    )
    with pytest.raises(FormatError, match=r"table.cells.NB\[6\]: needs 3 terms"):
        yamlio.loads(text, "fc.yaml")
